# bench/: speed figures for docs/performance.md (Google Benchmark): `make bench`.
add_executable(spacearm_bench PlantBench.cpp ModelBench.cpp ClosedLoopBench.cpp ReportBench.cpp
               SampledBench.cpp)
target_link_libraries(spacearm_bench PRIVATE spacearm_scenario spacearm_report benchmark::benchmark_main
                      spacearm_warnings)
# The trial arms' files (tests/arms/) are read from the source tree.
target_compile_definitions(spacearm_bench PRIVATE SPACEARM_SOURCE_DIR="${SPACEARM_SOURCE_DIR}")
