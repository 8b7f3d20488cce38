// Test helpers: the font file, the output directory for failure images, PNG files, flat lighting.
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

}  // namespace spacearm::graphics::render::test
