# model/: the constant description of the system and the DEM's dynamics in plain Eigen.
add_library(spacearm_model
  ManipulatorParameters.cpp
  RigidInertia.cpp
  DemParameters.cpp
  DemKinematics.cpp
  DemDynamics.cpp
  ReducedDynamics.cpp)
target_include_directories(spacearm_model PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_model PUBLIC Eigen3::Eigen PRIVATE spacearm_warnings)
