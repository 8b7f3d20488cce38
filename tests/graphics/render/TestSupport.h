// Test helpers: the font file, the output directory for failure images, PNG files, flat lighting,
// tolerant image comparison.
#pragma once

#include <string>
#include <string_view>

#include "graphics/raster/Image.h"
#include "graphics/render/Scene.h"

namespace spacearm::graphics::render::test {

// The bundled DejaVuSans.ttf if present, else the system's copy (loaded by path, not fontconfig).
std::string fontPath();

// A directory for images written by tests (created): $SPACEARM_TEST_OUTPUT_DIR or a temp dir.
std::string outputDir();

// Whole files, and images as PNG files (raster/Png.h).
std::string readFile(const std::string& path);
void writeFile(const std::string& path, std::string_view bytes);
graphics::raster::Image readPng(const std::string& path);
void writePng(const std::string& path, const graphics::raster::Image& image);

// Lighting under which a face turned to the camera (+z) shows exactly its colour.
Lighting flatLighting();

// |a - b| per channel at most tol (alpha ignored).
bool near(graphics::raster::Rgba8 a, graphics::raster::Rgba8 b, int tol);
graphics::raster::Rgba8 toRgba8(const Color& c);

// A sphere scaled by radii along the pose's axes.
Solid& addEllipsoid(Scene& scene, const Eigen::Isometry3d& pose, const Eigen::Vector3d& radii,
                    const Color& color);
// Frame axes at a pose: x red, y green, z blue arrows of the given length.
void addFrameAxes(Scene& scene, const Eigen::Isometry3d& pose, double length);

// Per-channel comparison of two images with a tolerance, and the difference image to inspect.
struct CompareOptions {
  int tolerance = 8;              // per channel, 0..255: software rasterizers differ by a few
  double maxBadFraction = 0.002;  // share of pixels allowed beyond the tolerance (edges)
};

struct CompareResult {
  bool sizesMatch = false;
  int maxDelta = 0;    // largest per-channel difference over the image
  long badPixels = 0;  // pixels with some channel beyond the tolerance
  double badFraction = 0.0;
  bool passed = false;
  graphics::raster::Image diff;  // greyed expected image, bad pixels in red, smaller in amber
  std::string summary() const;
};

CompareResult compareImages(const graphics::raster::Image& expected,
                            const graphics::raster::Image& actual,
                            const CompareOptions& options = CompareOptions());

}  // namespace spacearm::graphics::render::test
