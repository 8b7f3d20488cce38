# The gain tuner on plain functions with known optima (no simulation).
spacearm_add_test(tune_test SOURCES GainTunerTest.cpp LIBS spacearm_tune)
