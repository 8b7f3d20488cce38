// libOSMesa (and the LLVM it brings) is opened when the first context is made, not at start-up.
#include "graphics/render/OsMesa.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "graphics/render/OffscreenContext.h"

namespace spacearm::graphics::render {
namespace {

// Whether a library whose file name contains `name` is mapped into this process.
bool mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(name) != std::string::npos) return true;
  return false;
}

// ctest runs each test in a process of its own (gtest_discover_tests), so nothing has drawn
// before this one starts; with other tests in the same run, one of them may have.
TEST(OsMesa, IsOpenedWhenTheFirstContextIsMade) {
  if (::testing::UnitTest::GetInstance()->test_to_run_count() > 1 && mapped("libOSMesa"))
    GTEST_SKIP() << "another test of this process made a context first; run it alone";
  EXPECT_FALSE(mapped("libOSMesa"));
  EXPECT_FALSE(mapped("libLLVM"));
  OffscreenContext c(8, 8, 1);
  EXPECT_TRUE(mapped("libOSMesa"));
  EXPECT_TRUE(mapped("libLLVM"));
  EXPECT_NE(detail::osMesa().GetProcAddress("glEnable"), nullptr);
}

}  // namespace
}  // namespace spacearm::graphics::render
