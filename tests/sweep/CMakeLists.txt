spacearm_add_test(sweep_test SOURCES PlantDrawsTest.cpp SweepRunTest.cpp SweepDatabaseTest.cpp
  LIBS spacearm_sweep)
