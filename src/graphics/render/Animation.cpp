// WebPAnimEncoder driver: fixed configuration, single-threaded, no timestamps but frame times.
#include "graphics/render/Animation.h"

#include <webp/encode.h>
#include <webp/mux.h>

#include <algorithm>
#include <string>

#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

struct AnimatedWebpEncoder::Impl {
  int width = 0, height = 0;
  int frameDurationMs = 0;
  int timestamp = 0;
  int frames = 0;
  bool finished = false;
  WebPConfig config;
  std::unique_ptr<WebPAnimEncoder, void (*)(WebPAnimEncoder*)> enc{nullptr, WebPAnimEncoderDelete};
};

AnimatedWebpEncoder::AnimatedWebpEncoder(int width, int height, const AnimationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1) throw RenderError("encodeAnimatedWebp: the frames are empty");
  if (options.frameDurationMs <= 0) {
    throw RenderError("encodeAnimatedWebp: the frame duration must be positive");
  }
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  m.frameDurationMs = options.frameDurationMs;

  WebPAnimEncoderOptions encOptions;
  if (!WebPAnimEncoderOptionsInit(&encOptions)) {
    throw RenderError("libwebp: WebPAnimEncoderOptionsInit failed (library version mismatch?)");
  }
  const raster::Rgba8 bg = options.background;
  encOptions.anim_params.bgcolor = (std::uint32_t{bg.a} << 24) | (std::uint32_t{bg.r} << 16) |
                                   (std::uint32_t{bg.g} << 8) | std::uint32_t{bg.b};
  encOptions.anim_params.loop_count = options.loopCount;
  encOptions.minimize_size = 0;
  encOptions.allow_mixed = 0;
  encOptions.verbose = 0;
  if (options.keyframeEvery <= 0) {
    encOptions.kmax = 0;  // no key frames after the first
    encOptions.kmin = 0;
  } else if (options.keyframeEvery == 1) {
    encOptions.kmax = 1;
    encOptions.kmin = 0;
  } else {
    encOptions.kmax = options.keyframeEvery;
    encOptions.kmin = options.keyframeEvery / 2 + 1;
    if (encOptions.kmin >= encOptions.kmax) encOptions.kmin = encOptions.kmax - 1;
  }

  if (!WebPConfigInit(&m.config)) throw RenderError("libwebp: WebPConfigInit failed");
  m.config.lossless = options.lossless ? 1 : 0;
  m.config.quality = std::clamp(options.quality, 0.0f, 100.0f);
  m.config.method = std::clamp(options.method, 0, 6);
  m.config.thread_level = 0;
  m.config.exact = 0;
  if (!WebPValidateConfig(&m.config)) throw RenderError("libwebp: invalid encoder configuration");

  m.enc.reset(WebPAnimEncoderNew(width, height, &encOptions));
  if (!m.enc) throw RenderError("libwebp: WebPAnimEncoderNew failed");
}

AnimatedWebpEncoder::~AnimatedWebpEncoder() = default;

void AnimatedWebpEncoder::add(const raster::Image& f) {
  Impl& m = *impl_;
  if (m.finished) throw RenderError("encodeAnimatedWebp: a frame after the end");
  if (f.width() != m.width || f.height() != m.height) {
    throw RenderError("encodeAnimatedWebp: the frames differ in size");
  }
  WebPPicture pic;
  if (!WebPPictureInit(&pic)) throw RenderError("libwebp: WebPPictureInit failed");
  pic.width = m.width;
  pic.height = m.height;
  pic.use_argb = 1;
  if (!WebPPictureImportRGBA(&pic, f.bytes().data(), m.width * 4)) {
    WebPPictureFree(&pic);
    throw RenderError("libwebp: WebPPictureImportRGBA failed (out of memory?)");
  }
  const int ok = WebPAnimEncoderAdd(m.enc.get(), &pic, m.timestamp, &m.config);
  WebPPictureFree(&pic);
  if (!ok) {
    throw RenderError(std::string("libwebp: adding a frame failed: ") +
                      WebPAnimEncoderGetError(m.enc.get()));
  }
  m.timestamp += m.frameDurationMs;
  ++m.frames;
}

std::vector<std::uint8_t> AnimatedWebpEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) throw RenderError("encodeAnimatedWebp: finished twice");
  if (m.frames == 0) throw RenderError("encodeAnimatedWebp: no frames");
  m.finished = true;
  if (!WebPAnimEncoderAdd(m.enc.get(), nullptr, m.timestamp, nullptr)) {
    throw RenderError(std::string("libwebp: closing the animation failed: ") +
                      WebPAnimEncoderGetError(m.enc.get()));
  }
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAssemble(m.enc.get(), &data)) {
    throw RenderError(std::string("libwebp: assembling the animation failed: ") +
                      WebPAnimEncoderGetError(m.enc.get()));
  }
  std::vector<std::uint8_t> out(data.bytes, data.bytes + data.size);
  WebPDataClear(&data);
  return out;
}

std::vector<std::uint8_t> encodeAnimatedWebp(const std::vector<raster::Image>& frames,
                                             const AnimationOptions& options) {
  if (frames.empty()) throw RenderError("encodeAnimatedWebp: no frames");
  AnimatedWebpEncoder enc(frames.front().width(), frames.front().height(), options);
  for (const raster::Image& f : frames) enc.add(f);
  return enc.finish();
}

}  // namespace spacearm::graphics::render
