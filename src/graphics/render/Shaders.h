// The GL programs the Renderer draws with: lit solids and coloured lines (internal).
#pragma once

#include "graphics/render/GlApi.h"

namespace spacearm::graphics::render {

// The programs compiled and linked on the current context. Throws RenderError with the driver's
// log when one does not build.
GLuint solidProgram(const detail::GlApi& gl);
GLuint lineProgram(const detail::GlApi& gl);

}  // namespace spacearm::graphics::render
