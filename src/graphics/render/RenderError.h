// The one exception type of the render layer: what failed, in words a reader can act on.
#pragma once

#include <stdexcept>
#include <string>

namespace spacearm::graphics::render {

class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace spacearm::graphics::render
