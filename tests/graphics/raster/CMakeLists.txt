spacearm_add_test(raster_test SOURCES SurfacePngTest.cpp ImageTest.cpp PngTest.cpp TextTest.cpp
  Utf8Test.cpp LIBS spacearm_graphics)
