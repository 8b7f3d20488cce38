# Tests of the report layers, one folder a layer, and of the report proper.
add_subdirectory(files)
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)
add_subdirectory(compare)

# The report proper, its folders mirrored: figures/, frames/, pages/, audit/.
spacearm_add_test(report_test
  SOURCES figures/RunFiguresTest.cpp frames/ArmFramesTest.cpp frames/FilmstripInstantsTest.cpp
          pages/PagesTest.cpp
          audit/ClaimsTest.cpp audit/ClaimsConvergenceTest.cpp audit/Sha256Test.cpp
  LIBS spacearm_report spacearm_files spacearm_resources)
# Needs Debian's chromium at /usr/bin/chromium (skips, saying so, without it).
spacearm_add_test(report_screenshot_test SOURCES pages/PageScreenshotTest.cpp
  LIBS spacearm_report spacearm_files PkgConfig::Cairo)
# The sweep page: box-plot statistics and ECDFs, the figures and the page from rows.
spacearm_add_test(report_sweep_test SOURCES sweep/SweepStatisticsTest.cpp sweep/SweepPageTest.cpp
  LIBS spacearm_report)
