spacearm_add_test(base_test SOURCES InputFileTest.cpp JoinedTextTest.cpp QuotedTextTest.cpp
  Sha256Test.cpp LIBS spacearm_base)
