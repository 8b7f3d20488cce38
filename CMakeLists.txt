# spacearm: a checked reproduction of Kharabian (2014), fuzzy sliding-mode-PID control of a
# free-floating space manipulator through its dynamically equivalent manipulator (DEM).
cmake_minimum_required(VERSION 3.25)
project(spacearm VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# C++17: Simbody 3.7 headers have comparison operators that are ambiguous under C++20 rules.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Debian builds Simbody without NDEBUG, and some of its inline State code lays objects out
# differently under NDEBUG: defining it in our code corrupts memory. Keep asserts' NDEBUG off;
# Eigen's own asserts are turned off on their own.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>)

# Sanitizer and fuzzing builds (SPACEARM_SANITIZE, SPACEARM_FUZZ): docs/sanitizers.md.
include(cmake/Sanitizers.cmake)

# Every dependency is found once, here; the layers link the imported targets.
find_package(Simbody CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
# The scenario layer reads arms from URDF files (Debian's liburdfdom-dev, its own CMake config).
find_package(urdfdom CONFIG REQUIRED)
if(SPACEARM_FUZZ)
  # The fuzz build stops at the scenario layer, with compare's and merge's readers beside it.
  spacearm_header_only_tomlplusplus()
  find_package(nlohmann_json CONFIG REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo cairo-ft freetype2)
  pkg_check_modules(Deflate REQUIRED IMPORTED_TARGET libdeflate)
  pkg_check_modules(WebP REQUIRED IMPORTED_TARGET libwebp libwebpmux)
else()
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
# The gain tuner's optimizers (Debian's libnlopt-dev ships NLopt's own CMake config).
find_package(NLopt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo cairo-ft freetype2)
pkg_check_modules(Deflate REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(WebP REQUIRED IMPORTED_TARGET libwebp libwebpmux)
# libwebpdemux (the same Debian package): the render tests play animations back with libwebp's
# own player. Linked into them alone.
pkg_check_modules(WebPDemux REQUIRED IMPORTED_TARGET libwebpdemux)
# Collada (DAE) meshes of URDF visuals.
pkg_check_modules(Assimp REQUIRED IMPORTED_TARGET assimp)
# kainjow's mustache is one header with no CMake or pkg-config file of its own.
find_path(MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
add_library(kainjow::mustache INTERFACE IMPORTED)
target_include_directories(kainjow::mustache SYSTEM INTERFACE ${MUSTACHE_INCLUDE_DIR})
endif()

# Warnings on for our code only (imported targets' headers are system headers).
add_library(spacearm_warnings INTERFACE)
target_compile_options(spacearm_warnings INTERFACE -Wall -Wextra -Wpedantic)
# CI builds with warnings as errors, so that a new warning cannot land.
option(SPACEARM_WERROR "Treat spacearm's own warnings as errors" OFF)
if(SPACEARM_WERROR)
  target_compile_options(spacearm_warnings INTERFACE -Werror)
endif()

set(SPACEARM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# The commit, for the report's provenance ("unknown" outside a git checkout).
execute_process(COMMAND git -C ${CMAKE_CURRENT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE SPACEARM_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0)
  set(SPACEARM_COMMIT "unknown")
endif()
# Configured again when HEAD moves (a commit, a checkout, a reset: git writes HEAD or its
# reflog), so that an incremental build's provenance names its own commit; only the file that
# prints it is compiled again.
execute_process(COMMAND git -C ${CMAKE_CURRENT_SOURCE_DIR} rev-parse --absolute-git-dir
                OUTPUT_VARIABLE git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE git_dir_result)
if(git_dir_result EQUAL 0)
  foreach(moves_with_head ${git_dir}/HEAD ${git_dir}/logs/HEAD)
    if(EXISTS ${moves_with_head})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${moves_with_head})
    endif()
  endforeach()
endif()
add_subdirectory(src)

if(SPACEARM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
# The tests and benchmarks, and what only they need, behind CTest's usual switch: a build for
# the report alone (-DBUILD_TESTING=OFF) needs neither GoogleTest nor Google Benchmark.
option(BUILD_TESTING "Build the tests and the benchmarks" ON)
if(NOT BUILD_TESTING)
  return()
endif()
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
# Test-only: the fontconfig test's child releases fontconfig's configuration at exit (FcFini).
pkg_check_modules(Fontconfig REQUIRED IMPORTED_TARGET fontconfig)
# Test-only: the fuzzy map is checked against fuzzylite's.
pkg_check_modules(fuzzylite REQUIRED IMPORTED_TARGET fuzzylite)
enable_testing()
include(GoogleTest)
add_subdirectory(tests)
if(SPACEARM_SANITIZE)
  # Built on demand only (--target spacearm_bench): timings mean nothing under the sanitizers.
  add_subdirectory(bench EXCLUDE_FROM_ALL)
else()
  add_subdirectory(bench)
endif()
