spacearm_add_test(scenario_test SOURCES ScenarioLoaderTest.cpp ClosedLoopScenarioTest.cpp
  BadScenarioCorpusTest.cpp ScenarioWriterTest.cpp UrdfArmTest.cpp UrdfPublishedTest.cpp UrdfVisualsTest.cpp UrdfHostileTest.cpp
  ServicingArmTest.cpp JointNamesTest.cpp JointLimitsTest.cpp JointGainsTest.cpp
  VerificationCasesTest.cpp GeneralizedJacobianSimbodyTest.cpp JointInputReadersTest.cpp
  RestToRestTrackingTest.cpp IntegratorDefaultsTest.cpp EndEffectorTaskTest.cpp
  ReactionlessReachTest.cpp RmrcJointLawTest.cpp BaseMotionTest.cpp
  LIBS spacearm_scenario)
