# sweep/: robustness sweeps: plants drawn around the controller's model, each run's row, and the
# SQLite file that holds a sweep (or one shard of it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLite3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(spacearm_sweep PlantDraws.cpp SweepRun.cpp SweepDatabase.cpp SweepCsv.cpp)
target_include_directories(spacearm_sweep PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_sweep PUBLIC spacearm_scenario PRIVATE spacearm_base PkgConfig::SQLite3
                      spacearm_warnings)
