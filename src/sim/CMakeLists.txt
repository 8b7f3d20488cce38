# sim/: a run of a plant under a drive, its trace and its metrics.
add_library(spacearm_sim TorqueProfile.cpp Trace.cpp Run.cpp Stepper.cpp Dop853Stepper.cpp Simulation.cpp Metrics.cpp
  ControlledDrive.cpp Disturbance.cpp
  ClosedLoopTrace.cpp RunMetrics.cpp TaskMetrics.cpp RunVerdict.cpp MetricCatalog.cpp)
spacearm_layer(spacearm_sim)
target_link_libraries(spacearm_sim PUBLIC spacearm_plant spacearm_control PRIVATE spacearm_base spacearm_warnings)
