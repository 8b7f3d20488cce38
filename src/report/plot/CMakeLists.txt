# plot/: the Cairo figure layer (ticks, axes, series, bands, heat maps, bars; PNG/SVG/PDF).
add_library(spacearm_plot
  Color.cpp
  Colormap.cpp
  TextFormat.cpp
  Ticks.cpp
  ScaleTicks.cpp
  Fonts.cpp
  Text.cpp
  Legend.cpp
  Bars.cpp
  Layout.cpp
  Draw.cpp
  Output.cpp)
target_include_directories(spacearm_plot PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_plot PUBLIC PkgConfig::Cairo spacearm_raster
                      PRIVATE spacearm_files spacearm_warnings)
