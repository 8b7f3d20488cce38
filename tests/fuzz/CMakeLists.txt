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

# The output manifest's reader: its source compiled in (the output library needs the layers
# above scenario/, which the fuzz build leaves out); SHA-256 and the input bounds from base/.
add_executable(output_manifest_fuzz OutputManifestFuzz.cpp
               ${SPACEARM_SOURCE_DIR}/src/cli/OutputManifest.cpp)
target_include_directories(output_manifest_fuzz PRIVATE ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(output_manifest_fuzz PRIVATE spacearm_base spacearm_warnings)
target_compile_options(output_manifest_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
target_link_options(output_manifest_fuzz PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
set_target_properties(output_manifest_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# compare's readers (summary.json and metrics.json, trace.csv, PNG) and merge's SQLite reader,
# a target each; merge_seeds writes the sweep files .ci/sanitize seeds the last one with.
function(spacearm_reader_fuzz name source library)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} spacearm_warnings)
  target_compile_options(${name} PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
  target_link_options(${name} PRIVATE ${SPACEARM_FUZZ_TARGET_FLAGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()
spacearm_reader_fuzz(compare_json_fuzz CompareJsonFuzz.cpp spacearm_compare)
spacearm_reader_fuzz(compare_trace_fuzz CompareTraceFuzz.cpp spacearm_compare)
spacearm_reader_fuzz(compare_png_fuzz ComparePngFuzz.cpp spacearm_compare)
spacearm_reader_fuzz(merge_reader_fuzz MergeReaderFuzz.cpp spacearm_sweep)
add_executable(merge_seeds MergeSeeds.cpp)
target_link_libraries(merge_seeds PRIVATE spacearm_sweep spacearm_warnings)
set_target_properties(merge_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
