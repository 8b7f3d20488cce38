# raster/: what the plot and render layers share: PNG encoding of Cairo image surfaces
# (libdeflate), and font faces through FreeType alone.
add_library(spacearm_raster SurfacePng.cpp FontFace.cpp)
target_include_directories(spacearm_raster PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_raster PUBLIC PkgConfig::Cairo
                      PRIVATE spacearm_resources PkgConfig::Deflate spacearm_warnings)
