spacearm_add_test(raster_test SOURCES SurfacePngTest.cpp ImageTest.cpp PngTest.cpp TextTest.cpp
  LIBS spacearm_graphics)
