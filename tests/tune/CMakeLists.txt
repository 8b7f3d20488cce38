# The gain tuner on plain functions with known optima (no simulation); pid's stability condition
# on an arm's reduced inertia.
spacearm_add_test(tune_test SOURCES GainTunerTest.cpp PidStabilityTest.cpp TuneCriteriaTest.cpp TuneSpaceTest.cpp LIBS spacearm_tune)
