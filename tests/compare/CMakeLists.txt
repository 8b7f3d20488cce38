spacearm_add_test(compare_test
  SOURCES ImageDifferenceTest.cpp TolerancesTest.cpp TraceDifferenceTest.cpp
          ValueDifferenceTest.cpp ReportSideTest.cpp CompareOutputTest.cpp
          HostileInputTest.cpp ComparePageTest.cpp
  LIBS spacearm_compare)
