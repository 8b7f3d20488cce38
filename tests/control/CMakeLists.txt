# control/ tests: the fuzzy map (also against fuzzylite), references, the laws, Lyapunov functions.
spacearm_add_test(control_test
  SOURCES
    FuzzyGainSchedulerTest.cpp
    FuzzyliteComparisonTest.cpp
    ReferenceTest.cpp
    SmoothReferencesTest.cpp
    LawsTest.cpp
    GjmRmrcControllerTest.cpp
    LyapunovTest.cpp
    ControllerFactoryTest.cpp
    ControllerKindTest.cpp
    PerJointGainsTest.cpp
  LIBS spacearm_control PkgConfig::fuzzylite)

