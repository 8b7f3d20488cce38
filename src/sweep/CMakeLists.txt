# sweep/: robustness sweeps: plants drawn around the controller's model, each run's row, and the
# SQLite file that holds a sweep (or one shard of it), and its meta (what made it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLite3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(spacearm_sweep PlantDraws.cpp SweepRun.cpp SweepDatabase.cpp SweepCsv.cpp SweepMeta.cpp)
spacearm_layer(spacearm_sweep)
target_link_libraries(spacearm_sweep PUBLIC spacearm_scenario spacearm_base PRIVATE PkgConfig::SQLite3
                      spacearm_warnings)
