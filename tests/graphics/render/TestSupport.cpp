// Test helpers shared by the render tests.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "graphics/raster/Png.h"

namespace spacearm::graphics::render::test {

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

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path + " for reading");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void writeFile(const std::string& path, std::string_view bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error("cannot write " + path);
}

graphics::raster::Image readPng(const std::string& path) {
  return graphics::raster::decodePng(readFile(path));
}

void writePng(const std::string& path, const graphics::raster::Image& image) {
  writeFile(path, graphics::raster::encodePng(image));
}

Lighting flatLighting() {
  Lighting l;
  l.toLight = Eigen::Vector3d::UnitZ();
  l.ambient = 0.3f;
  l.diffuse = 0.7f;
  l.specular = 0.0f;
  return l;
}

bool near(graphics::raster::Rgba8 a, graphics::raster::Rgba8 b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

graphics::raster::Rgba8 toRgba8(const Color& c) {
  auto q = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  return graphics::raster::Rgba8{q(c.x()), q(c.y()), q(c.z()), 255};
}

}  // namespace spacearm::graphics::render::test
