# A preloaded library that kills spacearm at its N-th rename (the commit's steps).
add_library(kill_at_rename MODULE KillAtRename.cpp)
target_link_libraries(kill_at_rename PRIVATE ${CMAKE_DL_LIBS})
spacearm_add_test(cli_test SOURCES CliTest.cpp CommandLineTest.cpp OutputSafetyTest.cpp
  QuietOptionTest.cpp GjmCommandTest.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test spacearm kill_at_rename)
target_compile_definitions(cli_test PRIVATE KILL_AT_RENAME_LIB="$<TARGET_FILE:kill_at_rename>")

# The end-to-end report tests read two reports of one short case, made once by a fixture (two
# processes, --jobs 2 and --jobs 1) instead of once per test process.
set(reports_dir ${CMAKE_CURRENT_BINARY_DIR}/short-case-reports)
spacearm_add_test(report_command_test SOURCES ReportCommandTest.cpp
  LIBS nlohmann_json::nlohmann_json PkgConfig::Cairo
  PROPERTIES FIXTURES_REQUIRED short_case_reports)
target_compile_definitions(report_command_test PRIVATE SPACEARM_REPORTS_DIR="${reports_dir}")
add_dependencies(report_command_test spacearm)
add_test(NAME report_command_reports
  COMMAND sh -c "rm -rf '${reports_dir}' && mkdir -p '${reports_dir}' && \
'$<TARGET_FILE:spacearm>' report '${SPACEARM_SOURCE_DIR}/tests/cli/short-case.toml' --out '${reports_dir}/a' --jobs 2 && \
'$<TARGET_FILE:spacearm>' report '${SPACEARM_SOURCE_DIR}/tests/cli/short-case.toml' --out '${reports_dir}/b' --jobs 1")
set_tests_properties(report_command_reports PROPERTIES FIXTURES_SETUP short_case_reports TIMEOUT 600)

# `cmake --install`, then the installed copy moved and run from another folder.
add_test(NAME InstalledCopy.MakesTheSameReportElsewhere
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/InstalledCopy.sh ${CMAKE_BINARY_DIR} ${SPACEARM_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/installed-copy)
set_tests_properties(InstalledCopy.MakesTheSameReportElsewhere PROPERTIES TIMEOUT 600)

# Reports of arms and cases beyond the paper's (tests/cli/any-arm/: 3 links under pid and ctc, a
# tilted joint axis, open loop, the 6-joint URDF arm): made once by a fixture, twice (--jobs 2 into a/, 1 into b/).
set(any_arm_dir ${CMAKE_CURRENT_BINARY_DIR}/any-arm-reports)
set(any_arm_cases
  ${SPACEARM_SOURCE_DIR}/tests/cli/any-arm/three-link-pid-ctc.toml
  ${SPACEARM_SOURCE_DIR}/tests/cli/any-arm/tilted-axis.toml
  ${SPACEARM_SOURCE_DIR}/tests/cli/any-arm/open-loop-push.toml
  ${SPACEARM_SOURCE_DIR}/tests/cli/any-arm/urdf-six-joint.toml)
list(JOIN any_arm_cases "' '" any_arm_args)
spacearm_add_test(report_any_arm_test SOURCES ReportAnyArmTest.cpp
  LIBS nlohmann_json::nlohmann_json PROPERTIES FIXTURES_REQUIRED any_arm_reports)
target_compile_definitions(report_any_arm_test PRIVATE SPACEARM_ANY_ARM_DIR="${any_arm_dir}")
add_dependencies(report_any_arm_test spacearm)
add_test(NAME report_any_arm_reports
  COMMAND sh -c "rm -rf '${any_arm_dir}' && mkdir -p '${any_arm_dir}' && \
'$<TARGET_FILE:spacearm>' report '${any_arm_args}' --out '${any_arm_dir}/a' --jobs 2 && \
'$<TARGET_FILE:spacearm>' report '${any_arm_args}' --out '${any_arm_dir}/b' --jobs 1")
set_tests_properties(report_any_arm_reports PROPERTIES FIXTURES_SETUP any_arm_reports TIMEOUT 600)

# The compare tests read three reports of 0.5 s cases, made once: the baseline, the same case with
# one gain of pid changed, and the baseline's case beside a second case.
set(compare_dir ${CMAKE_CURRENT_BINARY_DIR}/compare-reports)
set(cases ${SPACEARM_SOURCE_DIR}/tests/cli)
add_test(NAME compare_command_reports
  COMMAND sh -c "rm -rf '${compare_dir}' && mkdir -p '${compare_dir}' && \
'$<TARGET_FILE:spacearm>' report '${cases}/compare-base.toml' --out '${compare_dir}/base' --jobs 2 && \
'$<TARGET_FILE:spacearm>' report '${cases}/compare-gain.toml' --out '${compare_dir}/gain' --jobs 2 && \
'$<TARGET_FILE:spacearm>' report '${cases}/compare-base.toml' '${cases}/compare-other.toml' --out '${compare_dir}/two' --jobs 2")
set_tests_properties(compare_command_reports PROPERTIES FIXTURES_SETUP compare_reports TIMEOUT 600)
spacearm_add_test(compare_command_test SOURCES CompareCommandTest.cpp
  LIBS nlohmann_json::nlohmann_json
  PROPERTIES FIXTURES_REQUIRED compare_reports)
target_compile_definitions(compare_command_test PRIVATE SPACEARM_COMPARE_DIR="${compare_dir}")
add_dependencies(compare_command_test spacearm)
# docs/ci-example.sh as written, the built spacearm injected through SPACEARM.
add_test(NAME CiExample.RunsAsWritten
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/CiExample.sh $<TARGET_FILE:spacearm> ${SPACEARM_SOURCE_DIR}
          ${compare_dir} ${CMAKE_CURRENT_BINARY_DIR}/ci-example)
set_tests_properties(CiExample.RunsAsWritten PROPERTIES FIXTURES_REQUIRED compare_reports TIMEOUT 600)

# `spacearm figure` and `frame` against the short case's report (the report_command fixture).
spacearm_add_test(figure_command_test SOURCES FigureCommandTest.cpp
  LIBS nlohmann_json::nlohmann_json PROPERTIES FIXTURES_REQUIRED short_case_reports)
target_compile_definitions(figure_command_test PRIVATE SPACEARM_REPORTS_DIR="${reports_dir}")
add_dependencies(figure_command_test spacearm)

# `spacearm list` against the tables it prints from.
spacearm_add_test(list_command_test SOURCES ListCommandTest.cpp
  LIBS spacearm_report spacearm_scenario nlohmann_json::nlohmann_json)
add_dependencies(list_command_test spacearm)
target_compile_definitions(list_command_test PRIVATE SPACEARM_DOCS_DIR="${SPACEARM_SOURCE_DIR}/docs")

# `spacearm run`'s lines and summary.json, beside the short case's report.
spacearm_add_test(run_summary_test SOURCES RunSummaryTest.cpp
  LIBS nlohmann_json::nlohmann_json PROPERTIES FIXTURES_REQUIRED short_case_reports)
target_compile_definitions(run_summary_test PRIVATE SPACEARM_REPORTS_DIR="${reports_dir}")
add_dependencies(run_summary_test spacearm)

# `spacearm report` with parts left out, beside the short case's full report.
spacearm_add_test(report_parts_test SOURCES ReportPartsTest.cpp
  LIBS nlohmann_json::nlohmann_json PROPERTIES FIXTURES_REQUIRED short_case_reports)
target_compile_definitions(report_parts_test PRIVATE SPACEARM_REPORTS_DIR="${reports_dir}")
add_dependencies(report_parts_test spacearm)

# `spacearm sweep` and `merge` through the executable: the CSV against the database, --only-run
# against its row, a failed run recorded, bad input refused.
spacearm_add_test(sweep_command_test SOURCES SweepCommandTest.cpp
  LIBS spacearm_sweep nlohmann_json::nlohmann_json)
add_dependencies(sweep_command_test spacearm)
# A sweep in 4 shards through GNU parallel, merged, against the unsharded sweep.
add_test(NAME SweepShards.MergedEqualsUnsharded
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/SweepShards.sh $<TARGET_FILE:spacearm> ${SPACEARM_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/sweep-shards)
set_tests_properties(SweepShards.MergedEqualsUnsharded PROPERTIES TIMEOUT 600)
# examples/slurm/sweep.sbatch with a stand-in sbatch: the array, the merge after it, the same page.
add_test(NAME SlurmExample.SubmitsTheArrayAndTheMergeAfterIt
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/SlurmExample.sh $<TARGET_FILE:spacearm> ${SPACEARM_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/slurm-example)
set_tests_properties(SlurmExample.SubmitsTheArrayAndTheMergeAfterIt PROPERTIES TIMEOUT 600)

# `spacearm tune` through the executable: a case's answer by hand, the tuned file run back, bad input.
spacearm_add_test(tune_command_test SOURCES TuneCommandTest.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(tune_command_test spacearm)

# The report's robustness and tuning section: its sweep against `spacearm sweep`, its tuned gains
# against `spacearm tune`, its compared numbers against the runs.
spacearm_add_test(report_robustness_test SOURCES ReportRobustnessTest.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(report_robustness_test spacearm)

# The output staging driven directly (forged markers, concurrency, a full tmpfs when root).
spacearm_add_test(output_staging_test SOURCES OutputStagingTest.cpp LIBS spacearm_cli)

# The report's run cache through the executable: warm and damaged caches against none.
spacearm_add_test(report_cache_command_test SOURCES ReportCacheTest.cpp)
add_dependencies(report_cache_command_test spacearm)

spacearm_plain_tests_environment()
