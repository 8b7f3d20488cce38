# raster/: what the plot and render layers share: the RGBA Image, its Cairo surfaces and PNG
# bytes (libdeflate writer, Cairo reader), font faces through FreeType alone, and the text code.
add_library(spacearm_raster Image.cpp CairoImage.cpp SurfacePng.cpp Png.cpp FontFace.cpp Text.cpp)
target_include_directories(spacearm_raster PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_raster PUBLIC PkgConfig::Cairo
                      PRIVATE spacearm_resources PkgConfig::Deflate spacearm_warnings)
