// Test helpers: the font file, the output directory for failure images, flat lighting.
#pragma once

#include <string>

#include "report/render/Image.h"
#include "report/render/Scene.h"

namespace spacearm::render::test {

// The bundled DejaVuSans.ttf if present, else the system's copy (loaded by path, not fontconfig).
std::string fontPath();

// A directory for images written by tests (created): $SPACEARM_TEST_OUTPUT_DIR or a temp dir.
std::string outputDir();

// Lighting under which a face turned to the camera (+z) shows exactly its colour.
Lighting flatLighting();

// |a - b| per channel at most tol (alpha ignored).
bool near(Rgba8 a, Rgba8 b, int tol);
Rgba8 toRgba8(const Color& c);

}  // namespace spacearm::render::test
