spacearm_add_test(tune_test SOURCES GainTunerTest.cpp LIBS spacearm_tune)
