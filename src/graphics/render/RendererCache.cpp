// One Renderer per sample count and supersampling, made on first use, resized to each frame.
// frame asked for.
#include "graphics/render/RendererCache.h"

#include "graphics/render/OffscreenContext.h"

namespace spacearm::graphics::render {

Renderer& RendererCache::get(int width, int height, int samples, int supersample) {
  std::unique_ptr<Renderer>& r = renderers_[{samples, supersample}];
  if (!r) {
    r = std::make_unique<Renderer>(width, height, samples, supersample);
  } else {
    r->resize(width, height);
  }
  return *r;
}

void RendererCache::release() {
  if (!renderers_.empty()) OffscreenContext::releaseCurrent();
}

}  // namespace spacearm::graphics::render
