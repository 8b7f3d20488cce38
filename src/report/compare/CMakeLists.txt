# compare/: two reports (or run outputs) side by side: what moved beyond tolerance, as data, a
# table, compare.json and a page.
# spacearm_compare_readers: the bounded, typed readers of a side's files and the differences, no
# pages; all the fuzz build needs of compare.
add_library(spacearm_compare_readers
  Tolerances.cpp
  ReportSide.cpp
  ValueDifference.cpp
  TraceDifference.cpp
  ImageDifference.cpp)
target_include_directories(spacearm_compare_readers PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_compare_readers
  PUBLIC spacearm_png nlohmann_json::nlohmann_json
  PRIVATE spacearm_base spacearm_sim tomlplusplus::tomlplusplus spacearm_warnings)
if(SPACEARM_FUZZ)
  return()
endif()
add_library(spacearm_compare
  CompareReports.cpp
  CompareText.cpp
  CompareJson.cpp
  ComparePage.cpp)
target_include_directories(spacearm_compare PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_compare
  PUBLIC spacearm_compare_readers spacearm_raster nlohmann_json::nlohmann_json
  PRIVATE spacearm_sim spacearm_resources tomlplusplus::tomlplusplus spacearm_warnings)
