// WebPAnimEncoder driver: fixed configuration, single-threaded, no timestamps but frame times.
#include "report/render/Animation.h"

#include <webp/encode.h>
#include <webp/mux.h>

#include <algorithm>
#include <memory>
#include <string>

#include "report/render/RenderError.h"

namespace spacearm::render {

std::vector<std::uint8_t> encodeAnimatedWebp(const std::vector<Image>& frames,
                                             const AnimationOptions& options) {
  if (frames.empty()) throw RenderError("encodeAnimatedWebp: no frames");
  const int w = frames.front().width(), h = frames.front().height();
  for (const Image& f : frames) {
    if (f.width() != w || f.height() != h) {
      throw RenderError("encodeAnimatedWebp: the frames differ in size");
    }
  }
  if (options.frameDurationMs <= 0) {
    throw RenderError("encodeAnimatedWebp: the frame duration must be positive");
  }

  WebPAnimEncoderOptions encOptions;
  if (!WebPAnimEncoderOptionsInit(&encOptions)) {
    throw RenderError("libwebp: WebPAnimEncoderOptionsInit failed (library version mismatch?)");
  }
  const Rgba8 bg = options.background;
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

  WebPConfig config;
  if (!WebPConfigInit(&config)) throw RenderError("libwebp: WebPConfigInit failed");
  config.lossless = options.lossless ? 1 : 0;
  config.quality = std::clamp(options.quality, 0.0f, 100.0f);
  config.method = std::clamp(options.method, 0, 6);
  config.thread_level = 0;
  config.exact = 0;
  if (!WebPValidateConfig(&config)) throw RenderError("libwebp: invalid encoder configuration");

  std::unique_ptr<WebPAnimEncoder, void (*)(WebPAnimEncoder*)> enc(
      WebPAnimEncoderNew(w, h, &encOptions), WebPAnimEncoderDelete);
  if (!enc) throw RenderError("libwebp: WebPAnimEncoderNew failed");

  int timestamp = 0;
  for (const Image& f : frames) {
    WebPPicture pic;
    if (!WebPPictureInit(&pic)) throw RenderError("libwebp: WebPPictureInit failed");
    pic.width = w;
    pic.height = h;
    pic.use_argb = 1;
    if (!WebPPictureImportRGBA(&pic, f.bytes().data(), w * 4)) {
      WebPPictureFree(&pic);
      throw RenderError("libwebp: WebPPictureImportRGBA failed (out of memory?)");
    }
    const int ok = WebPAnimEncoderAdd(enc.get(), &pic, timestamp, &config);
    WebPPictureFree(&pic);
    if (!ok) {
      throw RenderError(std::string("libwebp: adding a frame failed: ") +
                        WebPAnimEncoderGetError(enc.get()));
    }
    timestamp += options.frameDurationMs;
  }
  if (!WebPAnimEncoderAdd(enc.get(), nullptr, timestamp, nullptr)) {
    throw RenderError(std::string("libwebp: closing the animation failed: ") +
                      WebPAnimEncoderGetError(enc.get()));
  }
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAssemble(enc.get(), &data)) {
    throw RenderError(std::string("libwebp: assembling the animation failed: ") +
                      WebPAnimEncoderGetError(enc.get()));
  }
  std::vector<std::uint8_t> out(data.bytes, data.bytes + data.size);
  WebPDataClear(&data);
  return out;
}

}  // namespace spacearm::render
