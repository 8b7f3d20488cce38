# Tests of the report layers, one folder a layer.
add_subdirectory(plot)
add_subdirectory(render)
