# raster/: what the plot and render layers share: the RGBA Image, its Cairo surfaces and PNG
# bytes (libdeflate writer, Cairo reader), font faces through FreeType alone, and the text code.
# spacearm_png: Images and PNG bytes alone, no fonts (what compare decodes; the fuzz build has it).
add_library(spacearm_png Image.cpp CairoImage.cpp SurfacePng.cpp Png.cpp)
target_include_directories(spacearm_png PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_png PUBLIC PkgConfig::Cairo PRIVATE PkgConfig::Deflate spacearm_warnings)
if(SPACEARM_FUZZ)
  return()
endif()
add_library(spacearm_raster FontFace.cpp Text.cpp)
target_include_directories(spacearm_raster PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_raster PUBLIC spacearm_png PkgConfig::Cairo
                      PRIVATE spacearm_resources spacearm_warnings)
