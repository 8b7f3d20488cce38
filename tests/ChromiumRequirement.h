// The browser tests' one rule for a machine without Chromium: skip, saying why, unless
// SPACEARM_REQUIRE_CHROMIUM=1 (CI sets it), where a browser test that cannot run is a failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace spacearm::testing {

inline bool chromiumRequired() {
  const char* require = std::getenv("SPACEARM_REQUIRE_CHROMIUM");
  return require && std::string(require) == "1";
}

}  // namespace spacearm::testing

// In a test body (or a void helper it calls): fails under SPACEARM_REQUIRE_CHROMIUM=1, else skips.
#define SPACEARM_WITHOUT_CHROMIUM(why)                          \
  do {                                                          \
    if (spacearm::testing::chromiumRequired()) FAIL() << (why); \
    GTEST_SKIP() << (why);                                      \
  } while (0)
