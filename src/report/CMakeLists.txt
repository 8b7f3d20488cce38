# report/: the figures (plot/), the frames (render/) and the pages.
add_subdirectory(resources)
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)

# The report proper: it reads finished runs as data and writes figures, frames, pages, summary.
add_library(spacearm_report
  RunFigures.cpp
  TraceCsv.cpp
  ModelFigures.cpp
  FuzzyFigures.cpp
  ArmFrames.cpp
  MetricsJson.cpp
  Claims.cpp
  Readings.cpp
  Sha256.cpp
  Provenance.cpp
  Pages.cpp
  ReportBuilder.cpp)
target_include_directories(spacearm_report PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_report
  PUBLIC spacearm_plot spacearm_render spacearm_scenario nlohmann_json::nlohmann_json
  PRIVATE spacearm_resources PkgConfig::Cairo PkgConfig::WebP tomlplusplus::tomlplusplus
          spacearm_warnings)
target_compile_definitions(spacearm_report PRIVATE
  SPACEARM_VERSION="${PROJECT_VERSION}"
  SPACEARM_COMMIT="${SPACEARM_COMMIT}"
  SPACEARM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
