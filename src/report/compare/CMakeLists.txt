# compare/: two reports (or run outputs) side by side: what moved beyond tolerance, as data, a
# table, compare.json and a page.
add_library(spacearm_compare
  Tolerances.cpp
  ReportSide.cpp
  ValueDifference.cpp
  TraceDifference.cpp
  ImageDifference.cpp
  CompareReports.cpp
  CompareText.cpp
  CompareJson.cpp
  ComparePage.cpp)
target_include_directories(spacearm_compare PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_compare
  PUBLIC spacearm_raster nlohmann_json::nlohmann_json
  PRIVATE spacearm_base spacearm_sim spacearm_resources tomlplusplus::tomlplusplus spacearm_warnings)
