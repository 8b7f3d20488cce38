# The report's assembly, its folders mirrored: figures/, frames/, pages/, sections/, audit/.
spacearm_add_test(report_test
  SOURCES figures/RunFiguresTest.cpp figures/JointLabelsTest.cpp frames/ArmFramesTest.cpp frames/FilmstripInstantsTest.cpp
          sections/ScenarioSectionTest.cpp sections/SectionPartsTest.cpp pages/PagesTest.cpp
          pages/FigureContextTest.cpp pages/SweepPageTest.cpp pages/PageViewsTest.cpp
          audit/ClaimsConvergenceTest.cpp
  LIBS spacearm_report)
# Needs Debian's chromium at /usr/bin/chromium (skips, saying so, without it).
spacearm_add_test(report_screenshot_test SOURCES pages/PageScreenshotTest.cpp
  LIBS spacearm_report PkgConfig::Cairo)
# Runs the program (tests/cli/short-case.toml) and measures its pages in /usr/bin/chromium
# (skips, saying so, when chromium cannot start; SPACEARM_REQUIRE_CHROMIUM=1 makes that fail).
spacearm_add_test(report_browser_test SOURCES pages/FigureSizeBrowserTest.cpp
  LIBS spacearm_report nlohmann_json::nlohmann_json)
add_dependencies(report_browser_test spacearm)
