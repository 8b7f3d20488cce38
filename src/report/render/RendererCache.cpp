// One Renderer per (width, height, samples), made when first asked for.
#include "report/render/RendererCache.h"

namespace spacearm::render {

Renderer& RendererCache::get(int width, int height, int samples) {
  std::unique_ptr<Renderer>& r = renderers_[{width, height, samples}];
  if (!r) r = std::make_unique<Renderer>(width, height, samples);
  return *r;
}

}  // namespace spacearm::render
