# report/: the figures (plot/), the frames (render/) and the pages.
add_subdirectory(plot)
add_subdirectory(render)

# The report proper: per-run figures from traces (and the trace CSV reader).
add_library(spacearm_report RunFigures.cpp TraceCsv.cpp)
target_include_directories(spacearm_report PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_report PUBLIC spacearm_plot spacearm_sim PRIVATE spacearm_warnings)
