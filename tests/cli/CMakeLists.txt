spacearm_add_test(cli_test SOURCES CliTest.cpp CommandLineTest.cpp OutputSafetyTest.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test spacearm)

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
