// Renderers kept for reuse, one per sample count and supersampling: an OSMesa context and its
// compiled shaders cost more to make (~0.1 s with llvmpipe) than a frame does to draw, so frames of
// every size share one.
#pragma once

#include <map>
#include <memory>
#include <utility>

#include "graphics/render/Renderer.h"

namespace spacearm::graphics::render {

// Not thread-safe: one thread at a time uses a cache and its renderers (each draw makes its
// context current on the thread that draws); release() unbinds it before another thread takes
// the cache over.
class RendererCache {
 public:
  // The renderer of this sample count and supersampling (made on first use), its frame made
  // width x height: valid at that size until the next get() of the same two.
  Renderer& get(int width, int height, int samples, int supersample = 1);
  std::size_t size() const { return renderers_.size(); }
  // Leaves no context of the cache current on the calling thread.
  void release();

 private:
  std::map<std::pair<int, int>, std::unique_ptr<Renderer>> renderers_;
};

}  // namespace spacearm::graphics::render
