# Tests mirror src/: one executable a layer, discovered by ctest.

# Every test runs spacearm without the user's run cache (a test that means to use one passes
# --cache and a folder of its own).
set(SPACEARM_TEST_ENVIRONMENT "SPACEARM_NO_CACHE=1")
# The same for the tests a folder adds with add_test (called at the end of its CMakeLists.txt).
function(spacearm_plain_tests_environment)
  get_property(plain DIRECTORY PROPERTY TESTS)
  if(plain)
    set_tests_properties(${plain} PROPERTIES ENVIRONMENT ${SPACEARM_TEST_ENVIRONMENT})
  endif()
endfunction()
function(spacearm_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main spacearm_warnings)
  target_include_directories(${name} PRIVATE ${SPACEARM_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    SPACEARM_SOURCE_DIR="${SPACEARM_SOURCE_DIR}"
    SPACEARM_EXE="$<TARGET_FILE:spacearm>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 ENVIRONMENT ${SPACEARM_TEST_ENVIRONMENT} ${ARG_PROPERTIES})
endfunction()

add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(sweep)
add_subdirectory(tune)
add_subdirectory(study)
add_subdirectory(graphics)
add_subdirectory(compare)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(layout)
