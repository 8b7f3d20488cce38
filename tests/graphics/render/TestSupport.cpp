// Test helpers shared by the render tests.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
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

Solid& addEllipsoid(Scene& scene, const Eigen::Isometry3d& pose, const Eigen::Vector3d& radii,
                    const Color& color) {
  Solid& s = scene.addSphere(Eigen::Vector3d::Zero(), 1.0, color);
  Eigen::Affine3d t(pose.matrix());
  t.linear() = pose.linear() * radii.asDiagonal();
  s.transform = t;
  return s;
}

void addFrameAxes(Scene& scene, const Eigen::Isometry3d& pose, double length) {
  const Color colors[3] = {Color(0.84f, 0.19f, 0.15f), Color(0.20f, 0.63f, 0.17f),
                           Color(0.17f, 0.35f, 0.80f)};
  const double r = 0.025 * length;
  for (int i = 0; i < 3; ++i)
    scene.addArrow(pose.translation(), pose * (Eigen::Vector3d::Unit(i) * length), r, 0.22 * length,
                   colors[i]);
}

std::string CompareResult::summary() const {
  std::ostringstream s;
  if (!sizesMatch) return "image sizes differ";
  s << badPixels << " pixels (" << badFraction * 100 << "%) beyond tolerance, max channel delta "
    << maxDelta;
  return s.str();
}

CompareResult compareImages(const graphics::raster::Image& expected,
                            const graphics::raster::Image& actual, const CompareOptions& options) {
  CompareResult r;
  r.sizesMatch = expected.width() == actual.width() && expected.height() == actual.height();
  if (!r.sizesMatch) {
    r.passed = false;
    r.badPixels = static_cast<long>(std::max(expected.width(), actual.width())) *
                  std::max(expected.height(), actual.height());
    r.badFraction = 1.0;
    r.diff = graphics::raster::Image(std::max(expected.width(), actual.width()),
                                     std::max(expected.height(), actual.height()),
                                     graphics::raster::Rgba8{255, 0, 0, 255});
    return r;
  }
  const int w = expected.width(), h = expected.height();
  r.diff = graphics::raster::Image(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* e = expected.row(y);
    const std::uint8_t* a = actual.row(y);
    std::uint8_t* d = r.diff.row(y);
    for (int x = 0; x < w; ++x) {
      int delta = 0;
      for (int c = 0; c < 4; ++c) delta = std::max(delta, std::abs(e[4 * x + c] - a[4 * x + c]));
      r.maxDelta = std::max(r.maxDelta, delta);
      const int grey = (e[4 * x] * 3 + e[4 * x + 1] * 6 + e[4 * x + 2]) / 10;
      const auto faint = static_cast<std::uint8_t>(170 + grey / 3);
      if (delta > options.tolerance) {
        ++r.badPixels;
        d[4 * x] = 230;
        d[4 * x + 1] = 0;
        d[4 * x + 2] = 0;
      } else if (delta > 0) {
        d[4 * x] = 245;
        d[4 * x + 1] = static_cast<std::uint8_t>(200 - std::min(200, delta * 12));
        d[4 * x + 2] = 60;
      } else {
        d[4 * x] = d[4 * x + 1] = d[4 * x + 2] = faint;
      }
      d[4 * x + 3] = 255;
    }
  }
  r.badFraction = static_cast<double>(r.badPixels) / (static_cast<double>(w) * h);
  r.passed = r.badFraction <= options.maxBadFraction;
  return r;
}

}  // namespace spacearm::graphics::render::test
