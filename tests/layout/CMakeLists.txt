# The source tree's shape: the layers' includes, cycles, file and function lengths.
spacearm_add_test(layout_test SOURCES LayoutTest.cpp)
