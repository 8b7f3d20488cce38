spacearm_add_test(files_test SOURCES AtomicFileTest.cpp LIBS spacearm_files)
