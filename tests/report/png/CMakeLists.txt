spacearm_add_test(png_test SOURCES SurfacePngTest.cpp LIBS spacearm_png)
