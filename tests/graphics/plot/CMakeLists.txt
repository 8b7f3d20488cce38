# graphics/plot tests: ticks, labels, geometry, heat maps, legends, determinism, fontconfig.

# Renders a sample figure and a fontconfig-selected text in a child process (see FontconfigTest).
add_executable(plot_fontconfig_child FontconfigChild.cpp SampleFigures.cpp)
target_link_libraries(plot_fontconfig_child PRIVATE spacearm_graphics PkgConfig::Fontconfig
                      spacearm_warnings)

# Writes every sample figure to a folder: plot_samples OUTPUT_DIR.
add_executable(plot_samples SampleMain.cpp SampleFigures.cpp)
target_link_libraries(plot_samples PRIVATE spacearm_graphics spacearm_warnings)

spacearm_add_test(plot_test
  SOURCES
    TicksTest.cpp
    ScaleTicksTest.cpp
    TextFormatTest.cpp
    GeometryTest.cpp
    HeatMapTest.cpp
    LegendTest.cpp
    BarsTest.cpp
    DeterminismTest.cpp
    FontconfigTest.cpp
    SampleFiguresTest.cpp
    SampleFigures.cpp
  LIBS spacearm_graphics)
target_compile_definitions(plot_test PRIVATE
  PLOT_FONTCONFIG_CHILD="$<TARGET_FILE:plot_fontconfig_child>"
  PLOT_SAMPLES="$<TARGET_FILE:plot_samples>")
add_dependencies(plot_test plot_fontconfig_child plot_samples)
