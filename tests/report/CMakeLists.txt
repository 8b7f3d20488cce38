# Tests of the report layers, one folder a layer, and of the report proper.
add_subdirectory(files)
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)
add_subdirectory(compare)

# The report proper, its folders mirrored: figures/, frames/, pages/, audit/.
spacearm_add_test(report_test
  SOURCES figures/RunFiguresTest.cpp frames/ArmFramesTest.cpp frames/FilmstripInstantsTest.cpp
          ScenarioSectionTest.cpp SectionPartsTest.cpp pages/PagesTest.cpp pages/FigureContextTest.cpp
          audit/ClaimsTest.cpp audit/ClaimsConvergenceTest.cpp 
          audit/RobustnessClaimsTest.cpp robustness/GainComparisonTest.cpp
          robustness/RobustnessStudyTest.cpp
  LIBS spacearm_report spacearm_files spacearm_resources)
# The job pool the report's simulations and parts share.
spacearm_add_test(report_job_graph_test SOURCES JobGraphTest.cpp LIBS spacearm_report)
# Needs Debian's chromium at /usr/bin/chromium (skips, saying so, without it).
spacearm_add_test(report_screenshot_test SOURCES pages/PageScreenshotTest.cpp
  LIBS spacearm_report spacearm_files PkgConfig::Cairo)
# The sweep page: box-plot statistics and ECDFs, the figures and the page from rows.
spacearm_add_test(report_sweep_test SOURCES sweep/SweepStatisticsTest.cpp sweep/SweepPageTest.cpp
  LIBS spacearm_report)
# Runs the program (tests/cli/short-case.toml) and measures its pages in /usr/bin/chromium
# (skips, saying so, when chromium cannot start; SPACEARM_REQUIRE_CHROMIUM=1 makes that fail).
spacearm_add_test(report_browser_test SOURCES pages/FigureSizeBrowserTest.cpp
  LIBS spacearm_report nlohmann_json::nlohmann_json)
add_dependencies(report_browser_test spacearm)
