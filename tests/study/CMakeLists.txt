# study/: the claims audit, the gain comparison, the robustness study, the sweep statistics.
spacearm_add_test(study_test
  SOURCES ClaimsTest.cpp ClaimBoundariesTest.cpp RobustnessClaimsTest.cpp GainComparisonTest.cpp
          RobustnessStudyTest.cpp SweepStatisticsTest.cpp
  LIBS spacearm_study)
