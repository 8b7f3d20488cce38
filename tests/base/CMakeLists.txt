spacearm_add_test(base_test SOURCES InputFileTest.cpp QuotedTextTest.cpp LIBS spacearm_base)
