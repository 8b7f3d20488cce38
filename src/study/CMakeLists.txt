# study/: statistics over runs, as typed results with no drawing and no prose of pages: the
# robustness study (a sweep of drawn plants and the tuning of fixed gains), the gain comparison
# (fsmpid against the centre and the tuned gains), the claims audit and the sweep statistics.
add_library(spacearm_study RobustnessStudy.cpp GainComparison.cpp Claims.cpp SweepStatistics.cpp)
spacearm_layer(spacearm_study)
target_link_libraries(spacearm_study PUBLIC spacearm_sweep spacearm_tune PRIVATE spacearm_warnings)
