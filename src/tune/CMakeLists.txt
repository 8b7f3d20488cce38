# tune/: the gain tuner, NLopt's global search then a local polish, on any objective callback
# (GainTuner knows nothing of Simbody: its tests give it plain functions), and the tuning of a
# scenario's fixed gains (smpid, pid) through its runs: the criteria from the metric catalogue
# and the box from the gain ranges (used by `spacearm tune` and the report's study).
add_library(spacearm_tune GainTuner.cpp FixedGainTuning.cpp TuneSpace.cpp TuneCriteria.cpp PidStability.cpp)
spacearm_layer(spacearm_tune)
target_link_libraries(spacearm_tune PUBLIC spacearm_scenario PRIVATE NLopt::nlopt spacearm_base spacearm_warnings)
