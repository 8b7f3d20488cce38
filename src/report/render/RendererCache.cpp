// One Renderer per sample count, made when first asked for and resized to each frame asked for.
#include "report/render/RendererCache.h"

namespace spacearm::render {

Renderer& RendererCache::get(int width, int height, int samples) {
  std::unique_ptr<Renderer>& r = renderers_[samples];
  if (!r) {
    r = std::make_unique<Renderer>(width, height, samples);
  } else {
    r->resize(width, height);
  }
  return *r;
}

}  // namespace spacearm::render
