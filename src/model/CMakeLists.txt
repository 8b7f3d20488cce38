# model/: the constant description of the system and the DEM's dynamics in plain Eigen.
add_library(spacearm_model
  ManipulatorParameters.cpp
  JointNames.cpp
  RigidInertia.cpp
  DemParameters.cpp
  DemKinematics.cpp
  DemDynamics.cpp
  ReducedDynamics.cpp
  GeneralizedJacobian.cpp)
spacearm_layer(spacearm_model)
# Every layer may use base: it reaches them all through model.
target_link_libraries(spacearm_model PUBLIC spacearm_base Eigen3::Eigen PRIVATE spacearm_warnings)
