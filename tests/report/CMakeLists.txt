# The report's assembly, its folders mirrored: figures/, frames/, pages/, sections/, audit/.
spacearm_add_test(report_test
  SOURCES figures/RunFiguresTest.cpp figures/JointLabelsTest.cpp figures/LimitLinesTest.cpp figures/WrenchFigureTest.cpp figures/TaskFiguresTest.cpp frames/ArmFramesTest.cpp frames/ArmTaskTest.cpp frames/FilmstripInstantsTest.cpp
          sections/ScenarioSectionTest.cpp sections/SectionPartsTest.cpp pages/PagesTest.cpp
          pages/FigureContextTest.cpp pages/SweepPageTest.cpp pages/PageViewsTest.cpp
          audit/ClaimsConvergenceTest.cpp sections/StudySystemsTest.cpp ReplayDataTest.cpp
  LIBS spacearm_report)
target_compile_definitions(report_test PRIVATE SPACEARM_THREE_JS="${SPACEARM_THREE_JS}"
                           SPACEARM_THREE_COPYRIGHT="${SPACEARM_THREE_COPYRIGHT}")
# The arm frames' drawing and framing; an image against a reference (render's TestSupport).
spacearm_add_test(report_frames_test
  SOURCES frames/BaseBoxTest.cpp frames/FramingTest.cpp frames/ArmDrawingTest.cpp frames/SystemPictureTest.cpp
          ../graphics/render/TestSupport.cpp
  LIBS spacearm_report)
# Needs Debian's chromium at /usr/bin/chromium (skips, saying so, without it).
spacearm_add_test(report_screenshot_test SOURCES pages/PageScreenshotTest.cpp
  LIBS spacearm_report PkgConfig::Cairo)
# Runs the program (tests/cli/short-case.toml) and measures its pages in /usr/bin/chromium
# (skips, saying so, when chromium cannot start; SPACEARM_REQUIRE_CHROMIUM=1 makes that fail).
spacearm_add_test(report_browser_test SOURCES pages/FigureSizeBrowserTest.cpp
  LIBS spacearm_report nlohmann_json::nlohmann_json)
add_dependencies(report_browser_test spacearm)

# The index's framing, end to end: the default report (the paper's) and studies of a user's
# 3-link arm (tests/report/study/), each made once by a fixture.
set(framing_dir ${CMAKE_CURRENT_BINARY_DIR}/framing-reports)
set(study ${CMAKE_CURRENT_SOURCE_DIR}/study)
spacearm_add_test(report_framing_test SOURCES ReportFramingTest.cpp
  LIBS nlohmann_json::nlohmann_json
  PROPERTIES FIXTURES_REQUIRED framing_reports)
target_compile_definitions(report_framing_test PRIVATE SPACEARM_FRAMING_DIR="${framing_dir}")
add_dependencies(report_framing_test spacearm)
add_test(NAME report_framing_reports
  COMMAND sh -c "rm -rf '${framing_dir}' && mkdir -p '${framing_dir}' && \
'$<TARGET_FILE:spacearm>' report --out '${framing_dir}/paper' --jobs 2 --quiet && \
'$<TARGET_FILE:spacearm>' report '${study}/three-link.toml' '${study}/three-link-one.toml' --out '${framing_dir}/study' --jobs 2 --quiet && \
'$<TARGET_FILE:spacearm>' report '${study}/three-link.toml' --no-model-section --out '${framing_dir}/study-no-model' --jobs 2 --quiet && \
'$<TARGET_FILE:spacearm>' report '${study}/three-link.toml' --paper-sections --no-animation --out '${framing_dir}/study-paper' --jobs 2 --quiet && \
'$<TARGET_FILE:spacearm>' report '${study}/three-link.toml' --no-model-section --no-animation --no-interactive --out '${framing_dir}/study-still' --jobs 2 --quiet")
set_tests_properties(report_framing_reports PROPERTIES FIXTURES_SETUP framing_reports TIMEOUT 900)

# The case pages' replay and read-out plots in headless Chromium with software WebGL (no GPU),
# driven by Node over the DevTools pipe (tests/report/replay/): Debian's chromium and nodejs
# (.ci/packages/test; `make test` installs them).
find_program(SPACEARM_NODE NAMES node nodejs)
if(SPACEARM_NODE)
  add_test(NAME report_replay_browser
    COMMAND ${SPACEARM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay-browser-test.js
            $<TARGET_FILE:spacearm> /usr/bin/chromium ${SPACEARM_SOURCE_DIR}/assets/scenarios
            ${CMAKE_CURRENT_BINARY_DIR}/replay-browser)
else()
  add_test(NAME report_replay_browser
    COMMAND sh -c "echo 'report_replay_browser: node is missing: bash .ci/setup test installs nodejs' >&2; exit 1")
endif()
set_tests_properties(report_replay_browser PROPERTIES TIMEOUT 600)

# The run cache: its records (runs, tunings, drawn files), keys, entries' checks and bound.
spacearm_add_test(report_cache_test SOURCES cache/RunRecordTest.cpp cache/RunCacheTest.cpp
  cache/DrawnRecordTest.cpp
  LIBS spacearm_report)

spacearm_plain_tests_environment()
