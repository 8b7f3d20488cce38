# tests/fuzz/: libFuzzer targets, built only by the fuzz build (-DSPACEARM_FUZZ=ON, clang; see
# cmake/Sanitizers.cmake and docs/sanitizers.md). .ci/sanitize runs them for a bounded time.
# The URDF reader (src/scenario/UrdfArm.cpp) on its own.
add_executable(urdf_arm_fuzz UrdfArmFuzz.cpp)
target_link_libraries(urdf_arm_fuzz PRIVATE spacearm_scenario spacearm_warnings)
target_compile_options(urdf_arm_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
target_link_options(urdf_arm_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
set_target_properties(urdf_arm_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(scenario_loader_fuzz ScenarioLoaderFuzz.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE spacearm_scenario spacearm_warnings)
target_compile_options(scenario_loader_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
target_link_options(scenario_loader_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
set_target_properties(scenario_loader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
