# render/: headless OSMesa frames of Simbody decorations: scene, camera, captions, filmstrip,
# animated WebP (images, PNG and text from raster/).
add_library(spacearm_render
  GlApi.cpp
  OffscreenContext.cpp
  ImageCompare.cpp
  Scene.cpp
  Meshes.cpp
  Camera.cpp
  Views.cpp
  Renderer.cpp
  Font.cpp
  Text.cpp
  Caption.cpp
  Filmstrip.cpp
  Animation.cpp
  Compose.cpp
  SimbodyScene.cpp
  RendererCache.cpp)
target_include_directories(spacearm_render PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_render
  PUBLIC Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon spacearm_raster
  PRIVATE PkgConfig::OSMesa PkgConfig::Cairo PkgConfig::WebP spacearm_warnings)
