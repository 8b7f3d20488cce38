// OffscreenContext: a headless llvmpipe context with 4x MSAA, and clear errors when impossible.
#include <gtest/gtest.h>

#include <string>

#include "graphics/render/OffscreenContext.h"
#include "graphics/render/RenderError.h"
#include "graphics/render/Renderer.h"

using namespace spacearm::graphics::render;

namespace {

std::string errorOf(int w, int h, int samples) {
  try {
    OffscreenContext c(w, h, samples);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OffscreenContext, MakesACoreContextWithFourSamples) {
  OffscreenContext c(64, 48, 4);
  EXPECT_EQ(c.width(), 64);
  EXPECT_EQ(c.height(), 48);
  EXPECT_EQ(c.samples(), 4);
  EXPECT_NE(c.glVersion().find("Core Profile"), std::string::npos) << c.glVersion();
  EXPECT_FALSE(c.glRenderer().empty());
}

TEST(OffscreenContext, ZeroSizeIsAClearError) {
  const std::string msg = errorOf(0, 600, 4);
  EXPECT_NE(msg.find("OSMesa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0x600"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at least 1 pixel"), std::string::npos) << msg;
  EXPECT_NE(errorOf(800, -3, 4).find("OSMesa"), std::string::npos);
}

TEST(OffscreenContext, AbsurdlyHugeIsAClearError) {
  // Beyond what the driver allows on a side.
  const std::string side = errorOf(100000, 100, 4);
  EXPECT_NE(side.find("OSMesa"), std::string::npos) << side;
  EXPECT_NE(side.find("GL_MAX_RENDERBUFFER_SIZE"), std::string::npos) << side;
  // Within the side limit, but needing many GiB.
  const std::string memory = errorOf(16000, 16000, 4);
  EXPECT_NE(memory.find("OSMesa"), std::string::npos) << memory;
  EXPECT_NE(memory.find("GiB"), std::string::npos) << memory;
}

TEST(OffscreenContext, TooManySamplesIsAClearError) {
  const std::string msg = errorOf(64, 64, 64);
  EXPECT_NE(msg.find("OSMesa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("GL_MAX_SAMPLES"), std::string::npos) << msg;
}

TEST(OffscreenContext, RendererPassesTheErrorOn) {
  EXPECT_THROW(Renderer(0, 0), RenderError);
}
