// Renderers kept for reuse, one per sample count: an OSMesa context and its compiled shaders cost
// more to make (~0.1 s with llvmpipe) than a frame does to draw, so frames of every size share one.
#pragma once

#include <map>
#include <memory>

#include "report/render/Renderer.h"

namespace spacearm::render {

// Not thread-safe: a cache and its renderers belong to one thread (OSMesa binds a context to the
// thread that draws with it).
class RendererCache {
 public:
  // The renderer of this sample count (made on first use), its frame made width x height: valid
  // at that size until the next get() of the same sample count.
  Renderer& get(int width, int height, int samples);
  std::size_t size() const { return renderers_.size(); }

 private:
  std::map<int, std::unique_ptr<Renderer>> renderers_;
};

}  // namespace spacearm::render
