# Tests of render/: pixels where poses put them, MSAA, ghosts, reference image, determinism, errors.

# Not a test: example frames to look at and a frame-time measurement.
add_executable(spacearm_render_gallery EXCLUDE_FROM_ALL gallery.cpp TestArm.cpp TestSupport.cpp)
target_link_libraries(spacearm_render_gallery PRIVATE spacearm_graphics GTest::gtest spacearm_warnings)
target_compile_definitions(spacearm_render_gallery PRIVATE SPACEARM_SOURCE_DIR="${SPACEARM_SOURCE_DIR}")

spacearm_add_test(render_test
  SOURCES ContextTest.cpp OsMesaTest.cpp MeshTest.cpp CameraTest.cpp RenderTest.cpp OutputTest.cpp
          SimbodySceneTest.cpp MeshFileTest.cpp TestArm.cpp TestSupport.cpp
  LIBS spacearm_graphics PkgConfig::WebP PkgConfig::WebPDemux)
