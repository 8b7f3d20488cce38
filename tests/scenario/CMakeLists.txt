spacearm_add_test(scenario_test SOURCES ScenarioLoaderTest.cpp ClosedLoopScenarioTest.cpp
  LIBS spacearm_scenario)
