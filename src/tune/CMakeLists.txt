# tune/: the gain tuner, NLopt's global search then a local polish, on any objective callback
# (it knows nothing of Simbody: the command gives it the runs, the tests plain functions).
add_library(spacearm_tune GainTuner.cpp)
target_include_directories(spacearm_tune PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_tune PRIVATE NLopt::nlopt spacearm_warnings)

# The tuning of a scenario's fixed gains (smpid, pid) through its runs: the criteria from the
# metric catalogue and the box from the gain ranges (used by `spacearm tune` and the report).
add_library(spacearm_fixed_gains FixedGainTuning.cpp TuneCriteria.cpp)
target_include_directories(spacearm_fixed_gains PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_fixed_gains PUBLIC spacearm_tune spacearm_scenario
                      PRIVATE spacearm_warnings)
