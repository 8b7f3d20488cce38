// The animation: frames over the run as an animated WebP, each encoded as it is drawn.
#include <cmath>
#include <stdexcept>

#include "graphics/render/Animation.h"
#include "graphics/render/Filmstrip.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

using graphics::raster::Image;

std::vector<std::uint8_t> ArmFrames::animation(int frame_count, double fps) const {
  if (frame_count < 1) throw std::invalid_argument("ArmFrames::animation: need at least 1 frame");
  if (!(fps > 0 && fps <= 100)) {
    throw std::invalid_argument("ArmFrames::animation: fps must be in (0, 100]");
  }
  graphics::render::AnimationOptions ao;
  ao.frameDurationMs = std::max(10, static_cast<int>(std::lround(1000.0 / fps)));
  ao.lossless = impl_->opt.animation_lossless;
  if (!ao.lossless) ao.quality = impl_->opt.animation_quality;
  // Each frame encoded as it is drawn: only one is ever held.
  std::unique_ptr<graphics::render::AnimatedWebpEncoder> enc;
  for (std::size_t r : impl_->rowsAt(frame_count)) {
    const Image frame = impl_->render(r);
    if (!enc)
      enc = std::make_unique<graphics::render::AnimatedWebpEncoder>(frame.width(), frame.height(),
                                                                    ao);
    enc->add(frame);
  }
  return enc->finish();
}

}  // namespace spacearm::report
