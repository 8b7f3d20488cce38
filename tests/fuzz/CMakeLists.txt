# tests/fuzz/: libFuzzer targets, built only by the fuzz build (-DSPACEARM_FUZZ=ON, clang; see
# cmake/Sanitizers.cmake and docs/sanitizers.md). .ci/sanitize runs them for a bounded time.
add_executable(scenario_loader_fuzz ScenarioLoaderFuzz.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE spacearm_scenario spacearm_warnings)
target_compile_options(scenario_loader_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
target_link_options(scenario_loader_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
set_target_properties(scenario_loader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The output manifest's reader: its source compiled in (the output library needs the layers
# above scenario/, which the fuzz build leaves out); SHA-256 and the input bounds from base/.
add_executable(output_manifest_fuzz OutputManifestFuzz.cpp
               ${SPACEARM_SOURCE_DIR}/src/cli/OutputManifest.cpp)
target_include_directories(output_manifest_fuzz PRIVATE ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(output_manifest_fuzz PRIVATE spacearm_base spacearm_warnings)
target_compile_options(output_manifest_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
target_link_options(output_manifest_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
set_target_properties(output_manifest_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
