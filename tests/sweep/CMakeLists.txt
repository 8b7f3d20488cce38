spacearm_add_test(sweep_test SOURCES PlantDrawsTest.cpp SweepRunTest.cpp SweepDatabaseTest.cpp
  SweepDatabaseHostileTest.cpp
  LIBS spacearm_sweep)
# The hostile-file tests write their broken databases with SQLite itself.
pkg_check_modules(SQLite3 REQUIRED IMPORTED_TARGET sqlite3)
target_link_libraries(sweep_test PRIVATE PkgConfig::SQLite3)
