# render/: headless OSMesa frames of Simbody decorations: scene, camera, PNG, captions, filmstrip,
# animated WebP.
add_library(spacearm_render
  GlApi.cpp
  OffscreenContext.cpp
  Image.cpp
  CairoImage.cpp
  ImageIo.cpp
  ImageCompare.cpp
  Scene.cpp
  Meshes.cpp
  Camera.cpp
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
  PUBLIC Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon
  PRIVATE PkgConfig::OSMesa PkgConfig::Cairo PkgConfig::WebP spacearm_raster spacearm_warnings)
