// UTF-8 text made valid for drawing.
#pragma once

#include <string>
#include <string_view>

namespace spacearm::graphics::raster {

// s with every invalid UTF-8 sequence replaced by U+FFFD (cairo refuses invalid UTF-8, and
// titles come from user files).
std::string sanitizeUtf8(std::string_view s);

}  // namespace spacearm::graphics::raster
