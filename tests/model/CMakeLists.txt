spacearm_add_test(model_test
  SOURCES DemParametersTest.cpp DemKinematicsTest.cpp ReducedDynamicsTest.cpp
    ManipulatorParametersTest.cpp
    GeneralizedJacobianTest.cpp
  LIBS spacearm_model)
