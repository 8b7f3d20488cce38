# plant/: the only place that builds Simbody systems.
add_library(spacearm_plant Plant.cpp)
spacearm_layer(spacearm_plant)
target_link_libraries(spacearm_plant PUBLIC spacearm_model SimTKsimbody SimTKmath SimTKcommon
                      PRIVATE spacearm_warnings)
