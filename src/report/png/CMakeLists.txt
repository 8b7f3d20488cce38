# png/: PNG encoding of Cairo image surfaces (libdeflate), shared by the plot and render layers.
add_library(spacearm_png SurfacePng.cpp)
target_include_directories(spacearm_png PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_png PUBLIC PkgConfig::Cairo PRIVATE PkgConfig::Deflate spacearm_warnings)
