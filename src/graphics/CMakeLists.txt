# graphics/: pictures with no domain knowledge, one library in three parts: raster/ (the RGBA
# image, PNG bytes, font faces and shaped text), plot/ (Cairo figures: ticks, axes, series,
# bands, heat maps, bars; PNG/SVG/PDF) and render/ (headless OSMesa frames of Simbody
# decorations: scene, camera, captions, filmstrip, animated WebP).
set(png_sources raster/Image.cpp raster/CairoImage.cpp raster/SurfacePng.cpp raster/Png.cpp)
if(SPACEARM_FUZZ)
  # The fuzz build: the PNG reader compare decodes with, nothing that draws.
  add_library(spacearm_graphics ${png_sources})
  spacearm_layer(spacearm_graphics)
  target_link_libraries(spacearm_graphics PUBLIC PkgConfig::Cairo
                        PRIVATE PkgConfig::Deflate spacearm_warnings)
  return()
endif()
add_library(spacearm_graphics
  ${png_sources}
  raster/Font.cpp
  raster/Utf8.cpp
  raster/Text.cpp
  plot/Color.cpp
  plot/Colormap.cpp
  plot/TextFormat.cpp
  plot/Ticks.cpp
  plot/ScaleTicks.cpp
  plot/Legend.cpp
  plot/Bars.cpp
  plot/DataRanges.cpp
  plot/AxisTicks.cpp
  plot/PanelLegend.cpp
  plot/Layout.cpp
  plot/Draw.cpp
  plot/Output.cpp
  plot/FigureStore.cpp
  render/OsMesa.cpp
  render/GlApi.cpp
  render/OffscreenContext.cpp
  render/Scene.cpp
  render/Meshes.cpp
  render/Camera.cpp
  render/Views.cpp
  render/Shaders.cpp
  render/GridLayout.cpp
  render/DepthRange.cpp
  render/Downsample.cpp
  render/Renderer.cpp
  render/Caption.cpp
  render/Filmstrip.cpp
  render/Animation.cpp
  render/Compose.cpp
  render/SimbodyScene.cpp
  render/MeshFile.cpp
  render/RendererCache.cpp)
spacearm_layer(spacearm_graphics)
target_link_libraries(spacearm_graphics
  PUBLIC spacearm_base Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon PkgConfig::Cairo
  PRIVATE PkgConfig::Deflate PkgConfig::WebP PkgConfig::Assimp ${CMAKE_DL_LIBS}
          spacearm_warnings)
# OSMesa's headers only: the library is opened when the first frame is drawn (render/OsMesa.h).
target_include_directories(spacearm_graphics
  PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMesa,INTERFACE_INCLUDE_DIRECTORIES>)
