spacearm_add_test(scenario_test SOURCES ScenarioLoaderTest.cpp ClosedLoopScenarioTest.cpp
  BadScenarioCorpusTest.cpp ScenarioWriterTest.cpp UrdfArmTest.cpp UrdfVisualsTest.cpp UrdfHostileTest.cpp
  ServicingArmTest.cpp JointNamesTest.cpp JointGainsTest.cpp
  VerificationCasesTest.cpp
  LIBS spacearm_scenario)
