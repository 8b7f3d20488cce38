# control/: fuzzy gain scheduler, sliding-mode-PID law, baselines, references, Lyapunov functions.
add_library(spacearm_control
  Gains.cpp
  FuzzyGainScheduler.cpp
  Reference.cpp
  SmoothReferences.cpp
  Controller.cpp
  SlidingModePidController.cpp
  PidController.cpp
  ComputedTorqueController.cpp
  EndEffectorTask.cpp
  GjmRmrcController.cpp
  ControllerKind.cpp
  ControllerFactory.cpp
  Lyapunov.cpp)
spacearm_layer(spacearm_control)
target_link_libraries(spacearm_control PUBLIC spacearm_model Eigen3::Eigen PRIVATE spacearm_base spacearm_warnings)
