spacearm_add_test(base_test
  SOURCES InputFileTest.cpp Base64Test.cpp QuotedTextTest.cpp Sha256Test.cpp AtomicFileTest.cpp JobGraphTest.cpp JoinedTextTest.cpp SignificantDigitsTest.cpp
  LIBS spacearm_base)
