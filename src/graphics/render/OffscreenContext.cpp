// OSMesa context creation, multisample framebuffer objects, resolve and read-back.
#include "graphics/render/OffscreenContext.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "graphics/render/GlApi.h"
#include "graphics/render/OsMesa.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render {

namespace {

std::string sizeText(int w, int h) {
  std::ostringstream s;
  s << w << "x" << h;
  return s.str();
}

std::string gibText(std::uint64_t bytes) {
  std::ostringstream s;
  s.precision(3);
  s << static_cast<double>(bytes) / static_cast<double>(std::uint64_t{1} << 30) << " GiB";
  return s.str();
}

const char* fboStatusName(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_COMPLETE:
      return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED:
      return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
      return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default:
      return "an unknown framebuffer status";
  }
}

// The request's own limits, before any GL call: a size of at least 1 x 1, a sample count of at
// least 1, and framebuffer memory under kMaxFramebufferBytes.
void checkRequest(int width, int height, int samples, const std::string& what) {
  if (width <= 0 || height <= 0) {
    throw RenderError(what + "width and height must be at least 1 pixel");
  }
  if (samples < 1) throw RenderError(what + "the sample count must be at least 1");
  // Per sample: colour (4 bytes), depth+stencil (4) and a depth copy (4); plus the resolved
  // colour (4).
  const std::uint64_t bytes = static_cast<std::uint64_t>(width) *
                              static_cast<std::uint64_t>(height) *
                              (12u * static_cast<std::uint64_t>(samples) + 4u);
  if (bytes > OffscreenContext::kMaxFramebufferBytes) {
    throw RenderError(what + "it would need " + gibText(bytes) + ", above the limit of " +
                      gibText(OffscreenContext::kMaxFramebufferBytes));
  }
}

OSMesaContext createCoreContext() {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = detail::osMesa().CreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) {
    throw RenderError(
        "OSMesa: OSMesaCreateContextAttribs could not create a GL 3.3 core profile context "
        "(Mesa without OSMesa or llvmpipe support?)");
  }
  return ctx;
}

// What the errors of a width x height request open with.
std::string requestText(int width, int height, int samples) {
  return "OSMesa offscreen context: cannot make a " + sizeText(width, height) +
         " framebuffer with " + std::to_string(samples) + "x MSAA: ";
}

}  // namespace

void openRenderLibraries() {
  detail::osMesa();
}

void rasterizeOnCallingThreads() {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);  // read by llvmpipe when its screen is made
}

OffscreenContext::OffscreenContext(int width, int height, int samples)
    : width_(width),
      height_(height),
      samples_(samples),
      bufferWidth_(width),
      bufferHeight_(height) {
  const std::string what = requestText(width, height, samples);
  checkRequest(width, height, samples, what);
  context_ = createCoreContext();
  dummy_.assign(4, 0);
  try {
    loadGl();
    checkDriverLimits(what, width, height);
    makeDrawFramebuffer(what);
    // One sample: the draw target is read back as it is.
    if (samples_ > 1) makeResolveFramebuffer(what);
    gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  } catch (...) {
    destroy();
    throw;
  }
}

void OffscreenContext::loadGl() {
  makeCurrent();
  gl_ = &detail::gl();
  const auto* v = reinterpret_cast<const char*>(gl_->GetString(GL_VERSION));
  const auto* r = reinterpret_cast<const char*>(gl_->GetString(GL_RENDERER));
  version_ = v ? v : "";
  renderer_ = r ? r : "";
}

void OffscreenContext::checkDriverLimits(const std::string& what, int width, int height) {
  GLint maxSize = 0, maxSamples = 0;
  gl_->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  gl_->GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (width > maxSize || height > maxSize) {
    throw RenderError(what + "each side must be at most GL_MAX_RENDERBUFFER_SIZE = " +
                      std::to_string(maxSize) + " pixels on " + renderer_);
  }
  if (samples_ > 1 && samples_ > maxSamples) {
    throw RenderError(what + "GL_MAX_SAMPLES is " + std::to_string(maxSamples) + " on " +
                      renderer_);
  }
  while (gl_->GetError() != GL_NO_ERROR) {
  }
}

// A new renderbuffer, bound, allocated (with the draw target's samples, or one) and attached
// to the bound framebuffer.
unsigned OffscreenContext::attachRenderbuffer(unsigned attachment, unsigned format,
                                              bool multisample) {
  GLuint rb = 0;
  gl_->GenRenderbuffers(1, &rb);
  allocateRenderbuffer(rb, format, multisample);
  gl_->FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
  return rb;
}

// The storage of a renderbuffer at the buffers' size, left bound.
void OffscreenContext::allocateRenderbuffer(unsigned rb, unsigned format, bool multisample) {
  const detail::GlApi& gl = *gl_;
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
  if (multisample && samples_ > 1) {
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, format, bufferWidth_,
                                      bufferHeight_);
  } else {
    gl.RenderbufferStorage(GL_RENDERBUFFER, format, bufferWidth_, bufferHeight_);
  }
}

void OffscreenContext::checkFramebuffer(const std::string& what, const char* which) const {
  const GLenum err = gl_->GetError();
  if (err != GL_NO_ERROR) {
    throw RenderError(what + "allocating the " + std::string(which) + " failed with " +
                      detail::glErrorName(err));
  }
  const GLenum status = gl_->CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(what + "the " + std::string(which) + " is incomplete (" +
                      fboStatusName(status) + ")");
  }
}

void OffscreenContext::makeDrawFramebuffer(const std::string& what) {
  gl_->GenFramebuffers(1, &drawFbo_);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  drawColor_ = attachRenderbuffer(GL_COLOR_ATTACHMENT0, GL_RGBA8, true);
  drawDepth_ = attachRenderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, true);
  checkFramebuffer(what, "multisample draw framebuffer");
  if (samples_ > 1) {
    // The driver may grant more samples than asked for.
    GLint granted = 0;
    gl_->BindRenderbuffer(GL_RENDERBUFFER, drawColor_);
    gl_->GetIntegerv(GL_SAMPLES, &granted);
    if (granted > 0) samples_ = granted;
  }
}

void OffscreenContext::makeDepthCopyFramebuffer(const std::string& what) {
  gl_->GenFramebuffers(1, &depthFbo_);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, depthFbo_);
  depthSave_ = attachRenderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, true);
  gl_->DrawBuffer(GL_NONE);
  gl_->ReadBuffer(GL_NONE);
  checkFramebuffer(what, "depth copy framebuffer");
}

void OffscreenContext::makeResolveFramebuffer(const std::string& what) {
  gl_->GenFramebuffers(1, &resolveFbo_);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
  resolveColor_ = attachRenderbuffer(GL_COLOR_ATTACHMENT0, GL_RGBA8, false);
  checkFramebuffer(what, "resolve framebuffer");
}

OffscreenContext::~OffscreenContext() {
  destroy();
}

void OffscreenContext::destroy() {
  if (context_ != nullptr) {
    // Destroying the context frees its framebuffers, renderbuffers, buffers and programs.
    detail::osMesa().DestroyContext(static_cast<OSMesaContext>(context_));
    context_ = nullptr;
  }
}

void OffscreenContext::makeCurrent() {
  if (!detail::osMesa().MakeCurrent(static_cast<OSMesaContext>(context_), dummy_.data(),
                                    GL_UNSIGNED_BYTE, 1, 1)) {
    throw RenderError("OSMesa: OSMesaMakeCurrent failed for the offscreen context");
  }
}

void OffscreenContext::releaseCurrent() {
  detail::osMesa().MakeCurrent(nullptr, nullptr, 0, 0, 0);
}

void OffscreenContext::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (width <= 0 || height <= 0) {
    checkRequest(width, height, samples_, requestText(width, height, samples_));
  }
  const int bw = std::max(bufferWidth_, width), bh = std::max(bufferHeight_, height);
  if (bw != bufferWidth_ || bh != bufferHeight_) {
    const std::string what = requestText(bw, bh, samples_);
    checkRequest(bw, bh, samples_, what);
    makeCurrent();
    checkDriverLimits(what, bw, bh);
    bufferWidth_ = bw;
    bufferHeight_ = bh;
    // The renderbuffers stay attached to their framebuffers through a new storage.
    allocateRenderbuffer(drawColor_, GL_RGBA8, true);
    allocateRenderbuffer(drawDepth_, GL_DEPTH24_STENCIL8, true);
    if (resolveFbo_ != 0) allocateRenderbuffer(resolveColor_, GL_RGBA8, false);
    if (depthFbo_ != 0) {
      allocateRenderbuffer(depthSave_, GL_DEPTH24_STENCIL8, true);
      gl_->BindFramebuffer(GL_FRAMEBUFFER, depthFbo_);
      checkFramebuffer(what, "depth copy framebuffer");
    }
    if (resolveFbo_ != 0) {
      gl_->BindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
      checkFramebuffer(what, "resolve framebuffer");
    }
    gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    checkFramebuffer(what, "multisample draw framebuffer");
  }
  width_ = width;
  height_ = height;
}

void OffscreenContext::bindForDrawing() {
  makeCurrent();
  gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  gl_->Viewport(0, 0, width_, height_);
}

void OffscreenContext::saveDepth() {
  // Made on first use: most scenes never need it, and it is as large as the draw target's depth.
  if (depthFbo_ == 0) {
    makeDepthCopyFramebuffer(requestText(bufferWidth_, bufferHeight_, samples_));
  }
  gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
  gl_->BindFramebuffer(GL_DRAW_FRAMEBUFFER, depthFbo_);
  gl_->BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT,
                       GL_NEAREST);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
}

void OffscreenContext::restoreDepth() {
  gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, depthFbo_);
  gl_->BindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo_);
  gl_->BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT,
                       GL_NEAREST);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
}

void OffscreenContext::resolve() {
  const detail::GlApi& gl = *gl_;
  if (resolveFbo_ != 0) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    gl.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  }
}

const std::uint8_t* OffscreenContext::readRows(int first, int count) {
  if (first < 0 || count < 0 || first + count > height_)
    throw RenderError("OSMesa offscreen context: rows " + std::to_string(first) + " to " +
                      std::to_string(first + count) + " are outside the frame");
  const detail::GlApi& gl = *gl_;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_ != 0 ? resolveFbo_ : drawFbo_);
  gl_->ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  // Kept between reads and not cleared: glReadPixels writes every byte.
  readBuffer_.resize(static_cast<std::size_t>(width_) * count * 4);
  gl_->ReadPixels(0, first, width_, count, GL_RGBA, GL_UNSIGNED_BYTE, readBuffer_.data());
  const GLenum err = gl_->GetError();
  gl.BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  if (err != GL_NO_ERROR) {
    throw RenderError(std::string("OSMesa offscreen context: resolve and read-back failed with ") +
                      detail::glErrorName(err));
  }
  return readBuffer_.data();
}

raster::Image OffscreenContext::resolveAndRead() {
  resolve();
  const std::uint8_t* pixels = readRows(0, height_);
  // GL's rows run bottom-up.
  const std::size_t rowBytes = static_cast<std::size_t>(width_) * 4;
  raster::Image out(width_, height_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(out.row(y), pixels + (height_ - 1 - y) * rowBytes, rowBytes);
  return out;
}

}  // namespace spacearm::graphics::render
