# tune/: the gain tuner, NLopt's global search then a local polish, on any objective callback
# (it knows nothing of Simbody: the command gives it the runs, the tests plain functions).
add_library(spacearm_tune GainTuner.cpp)
target_include_directories(spacearm_tune PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_tune PRIVATE NLopt::nlopt spacearm_warnings)
