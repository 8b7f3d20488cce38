spacearm_add_test(sim_test
  SOURCES EquivalenceTest.cpp ConservationTest.cpp TraceTest.cpp MetricsTest.cpp ClosedLoopTest.cpp
          RunMetricsTest.cpp SimulationTest.cpp RunLimitsTest.cpp LyapunovRateTest.cpp
          SampledTraceTest.cpp RunVerdictTest.cpp DisturbanceTest.cpp Dop853StepperTest.cpp
  LIBS spacearm_scenario)
