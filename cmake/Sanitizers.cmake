# Sanitizer and fuzzing builds (docs/sanitizers.md; run by .ci/sanitize). Both are off by default.
#
# SPACEARM_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on the compile and link of every
#   project target (libraries, tests, benchmarks, the spacearm executable). Meant for gcc and
#   RelWithDebInfo (the NDEBUG stripping of the top-level file still applies).
# SPACEARM_FUZZ: clang only. The libraries the scenario loader needs (model, plant, control, sim,
#   scenario), built with -fsanitize=fuzzer-no-link,address,undefined, and the libFuzzer target
#   of tests/fuzz/ (-fsanitize=fuzzer,address,undefined); no tests, benchmarks, report or CLI.
#   toml++ is compiled from its headers there so that the TOML parser is instrumented too.
option(SPACEARM_SANITIZE "Build every target with -fsanitize=address,undefined" OFF)
option(SPACEARM_FUZZ "Build only the scenario libraries and the libFuzzer target (clang)" OFF)

if(SPACEARM_SANITIZE AND SPACEARM_FUZZ)
  message(FATAL_ERROR "SPACEARM_SANITIZE and SPACEARM_FUZZ are separate builds: choose one")
endif()

# Shared by both builds: report every UB as an error (no recovery), keep frames for the stacks.
set(SPACEARM_SANITIZER_COMMON_FLAGS -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

if(SPACEARM_SANITIZE)
  set(flags -fsanitize=address,undefined ${SPACEARM_SANITIZER_COMMON_FLAGS})
  add_compile_options(${flags})
  add_link_options(${flags})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's flow-based warnings misfire under -fsanitize (its manual says so for
    # -Wmaybe-uninitialized): here in libstdc++'s <regex> and Simbody's Rotation, never in ours.
    add_compile_options(-Wno-maybe-uninitialized -Wno-array-bounds)
  endif()
  message(STATUS "spacearm: AddressSanitizer + UndefinedBehaviorSanitizer build")
endif()

if(SPACEARM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPACEARM_FUZZ needs clang (libFuzzer), e.g. "
                        "-DCMAKE_CXX_COMPILER=clang++-14; this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Libraries: coverage instrumentation without libFuzzer's main; the target adds `fuzzer`.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      ${SPACEARM_SANITIZER_COMMON_FLAGS}
                      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
  set(SPACEARM_FUZZ_TARGET_FLAGS -fsanitize=fuzzer,address,undefined
                                 ${SPACEARM_SANITIZER_COMMON_FLAGS})
  message(STATUS "spacearm: libFuzzer build (scenario libraries and tests/fuzz only)")
endif()

# The toml++ target of the fuzz build: Debian's headers in header-only mode, in place of the
# shared libtomlplusplus (which is not instrumented: no coverage feedback, no ASan checks).
# toml++'s internal asserts are compiled out, as in Debian's library (built with NDEBUG, where
# gcc 12 also drops its TOML_ASSUME hints): the fuzzer tests the parser the program runs. With
# them in, `[[[` aborts in parse_key (docs/sanitizers.md, "Findings").
function(spacearm_header_only_tomlplusplus)
  find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
  add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED GLOBAL)
  # (/usr/include, a compiler default: CMake leaves it off the command line)
  target_include_directories(tomlplusplus::tomlplusplus INTERFACE ${TOMLPLUSPLUS_INCLUDE_DIR})
  target_compile_definitions(tomlplusplus::tomlplusplus INTERFACE TOML_HEADER_ONLY=1)
  target_compile_options(tomlplusplus::tomlplusplus INTERFACE
                         "SHELL:-include ${PROJECT_SOURCE_DIR}/tests/fuzz/TomlConfig.h")
endfunction()
