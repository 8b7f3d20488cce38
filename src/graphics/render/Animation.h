// An animated WebP from frames (WebPAnimEncoder): same frames and options give the same bytes.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "graphics/raster/Image.h"

namespace spacearm::graphics::render {

struct AnimationOptions {
  int frameDurationMs = 50;  // every frame shows this long
  bool lossless = true;      // lossless (exact pixels) or lossy at `quality`
  float quality = 50;        // lossy: 0..100; lossless: effort 0..100
  int method = 2;            // 0 (fast) .. 6 (small); 2 and 50 are about 6x faster than 4 and
                             // 75 for lossless frames of an arm, and about 2% larger
  int loopCount = 0;         // 0: loop forever
  // At most this many frames between key frames (for seeking); 1: every frame; 0: only the
  // first. Each key-frame candidate is a second encoding of its frame: a short loop does best
  // with 0 (a third less time and a little smaller than 24 for an arm's 36 frames).
  int keyframeEvery = 0;
  raster::Rgba8 background = raster::Rgba8{255, 255, 255, 255};
};

// Frames in, one at a time, so that a caller need not hold them all: the encoder keeps what it
// needs (the previous frame, the candidates). Not copyable; one animation per encoder.
class AnimatedWebpEncoder {
 public:
  // Throws RenderError for a non-positive frame duration or a size below 1 x 1.
  AnimatedWebpEncoder(int width, int height, const AnimationOptions& options = AnimationOptions());
  ~AnimatedWebpEncoder();
  AnimatedWebpEncoder(const AnimatedWebpEncoder&) = delete;
  AnimatedWebpEncoder& operator=(const AnimatedWebpEncoder&) = delete;

  // Throws RenderError for a frame of another size or an encoder failure (libwebp's message).
  void add(const raster::Image& frame);
  // The animation; no frame may be added after it. Throws RenderError if there was no frame.
  std::vector<std::uint8_t> finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Frames of one size, in order. Throws RenderError on empty input, mixed sizes or an encoder
// failure (with libwebp's message).
std::vector<std::uint8_t> encodeAnimatedWebp(const std::vector<raster::Image>& frames,
                                             const AnimationOptions& options = AnimationOptions());

}  // namespace spacearm::graphics::render
