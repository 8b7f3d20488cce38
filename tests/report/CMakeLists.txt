# Tests of the report layers, one folder a layer, and of the report proper.
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)

spacearm_add_test(report_test
  SOURCES RunFiguresTest.cpp TraceCsvTest.cpp Sha256Test.cpp PagesTest.cpp ArmFramesTest.cpp
          ClaimsTest.cpp
  LIBS spacearm_report spacearm_resources)
# Needs Debian's chromium at /usr/bin/chromium (skips, saying so, without it).
spacearm_add_test(report_screenshot_test SOURCES PageScreenshotTest.cpp
  LIBS spacearm_report PkgConfig::Cairo)
