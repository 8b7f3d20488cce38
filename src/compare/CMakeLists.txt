# compare/: two reports (or run outputs) side by side: what moved beyond tolerance, as data, a
# table, compare.json and a page. Beside report/, not in it: it reads a report's files, never
# the report's code.
set(reader_sources Tolerances.cpp ReportSide.cpp ValueDifference.cpp TraceDifference.cpp
                   ImageDifference.cpp)
if(SPACEARM_FUZZ)
  # The fuzz build: the bounded, typed readers of a side's files and the differences, no pages.
  add_library(spacearm_compare ${reader_sources})
else()
  add_library(spacearm_compare ${reader_sources} CompareReports.cpp CompareText.cpp
                               CompareJson.cpp ComparePageView.cpp ComparePage.cpp)
endif()
spacearm_layer(spacearm_compare)
target_link_libraries(spacearm_compare
  PUBLIC spacearm_graphics spacearm_base nlohmann_json::nlohmann_json
  PRIVATE spacearm_sim tomlplusplus::tomlplusplus spacearm_warnings)
