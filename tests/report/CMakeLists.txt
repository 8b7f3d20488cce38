# Tests of the report layers, one folder a layer.
add_subdirectory(plot)
add_subdirectory(render)

spacearm_add_test(report_test SOURCES RunFiguresTest.cpp TraceCsvTest.cpp LIBS spacearm_report)
