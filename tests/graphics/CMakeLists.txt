# graphics/: a test executable for each of its three parts.
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)
