// Fuzz build only, force-included wherever toml++ is (cmake/Sanitizers.cmake): its internal
// asserts compiled out, as in Debian's libtomlplusplus (built with NDEBUG), so that the fuzzer
// tests the parser the program runs. (NDEBUG itself stays off: see the top-level CMakeLists.txt.)
#pragma once

#define TOML_ASSERT(expr) static_assert(true)
