// Test helpers shared by the render tests.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace spacearm::render::test {

std::string fontPath() {
  const std::string bundled = std::string(SPACEARM_SOURCE_DIR) + "/assets/fonts/DejaVuSans.ttf";
  if (std::filesystem::exists(bundled)) return bundled;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

std::string outputDir() {
  const char* env = std::getenv("SPACEARM_TEST_OUTPUT_DIR");
  std::filesystem::path dir = env && *env
                                  ? std::filesystem::path(env)
                                  : std::filesystem::path(::testing::TempDir()) / "spacearm_render";
  std::filesystem::create_directories(dir);
  return dir.string();
}

Lighting flatLighting() {
  Lighting l;
  l.toLight = Eigen::Vector3d::UnitZ();
  l.ambient = 0.3f;
  l.diffuse = 0.7f;
  l.specular = 0.0f;
  return l;
}

bool near(Rgba8 a, Rgba8 b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

Rgba8 toRgba8(const Color& c) {
  auto q = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  return Rgba8{q(c.x()), q(c.y()), q(c.z()), 255};
}

}  // namespace spacearm::render::test
