// A headless OSMesa GL 3.3 core context with a 4x multisample framebuffer and its resolve target.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graphics/raster/Image.h"

namespace spacearm::graphics::render {

namespace detail {
struct GlApi;
}

// llvmpipe rasterizes on threads of its own, one per core by default (LP_NUM_THREADS). A caller
// whose own threads already keep every core busy asks it to rasterize on the calling threads
// instead, so that its threads do not compete with llvmpipe's. Call before the process's first
// context and while no other thread runs (it sets the environment); a value the user set is kept.
void rasterizeOnCallingThreads();

// Opens libOSMesa and the LLVM it loads, as the first context does (render/OsMesa.h): for a
// caller that lists the process's libraries before it draws (the run cache's program identity).
// Throws RenderError when the library cannot be opened.
void openRenderLibraries();

// Owns an OSMesa context (no display, no GPU: llvmpipe) and framebuffer objects: a draw target
// with `samples` samples per pixel (colour RGBA8, depth 24 + stencil 8), a copy of its depth
// (made by the first saveDepth), and, with more than one sample, a single-sample target it is
// resolved into (glBlitFramebuffer) before glReadPixels.
// Construction throws RenderError, with text naming OSMesa and what failed, when the context or
// the framebuffers cannot be made (zero or too large a size, too many samples, no memory).
//
// The frame (width() x height()) is the framebuffers' bottom-left corner in GL terms, their
// first rows in memory: resize() to a smaller frame keeps the buffers, and a larger one grows
// them, so one context (its shaders and llvmpipe's compiled variants of them) serves frames of
// every size. llvmpipe's pixels depend on a pixel's position in the buffers, not on their size.
class OffscreenContext {
 public:
  // The largest framebuffer memory (all attachments, all samples) a context may ask for.
  static constexpr std::uint64_t kMaxFramebufferBytes = std::uint64_t{2} << 30;

  OffscreenContext(int width, int height, int samples = 4);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }  // as granted by the driver

  // Makes the frame width x height, growing the framebuffers (to the larger of their size and
  // this one on each side) when it does not fit. Throws RenderError as construction does.
  void resize(int width, int height);
  int bufferWidth() const { return bufferWidth_; }
  int bufferHeight() const { return bufferHeight_; }

  // Makes the context current on this thread and binds the draw framebuffer.
  void bindForDrawing();
  // Leaves no OSMesa context current on this thread.
  static void releaseCurrent();

  // Resolves the frame of the draw framebuffer and reads it back, top row first.
  raster::Image resolveAndRead();
  // The same in parts, for a caller that copies the pixels anyway: resolve() once, then
  // readRows(first, count) for GL rows [first, first + count) (counted from the bottom), each
  // width() RGBA pixels, bottom row first, in a buffer the context keeps (valid until its next
  // read): a band at a time, so that no whole frame is held twice.
  void resolve();
  const std::uint8_t* readRows(int first, int count);

  // Saves / restores the frame's depth in the draw framebuffer (same sample count). The first
  // save makes the copy's framebuffer (RenderError when it cannot).
  void saveDepth();
  void restoreDepth();

  const detail::GlApi& gl() const { return *gl_; }
  const std::string& glVersion() const { return version_; }
  const std::string& glRenderer() const { return renderer_; }

 private:
  // The construction's steps; `what` opens their error messages.
  void loadGl();
  void checkDriverLimits(const std::string& what, int width, int height);
  void makeDrawFramebuffer(const std::string& what);
  void makeDepthCopyFramebuffer(const std::string& what);
  void makeResolveFramebuffer(const std::string& what);
  unsigned attachRenderbuffer(unsigned attachment, unsigned format, bool multisample);
  void allocateRenderbuffer(unsigned rb, unsigned format, bool multisample);
  void checkFramebuffer(const std::string& what, const char* which) const;

  void makeCurrent();
  void destroy();

  int width_, height_, samples_;
  int bufferWidth_, bufferHeight_;        // of the framebuffers, at least the frame's
  void* context_ = nullptr;               // OSMesaContext
  std::vector<std::uint8_t> dummy_;       // OSMesa's own (unused) colour buffer
  std::vector<std::uint8_t> readBuffer_;  // the last rows read, bottom row first
  const detail::GlApi* gl_ = nullptr;     // the process's (detail::gl())
  unsigned drawFbo_ = 0, drawColor_ = 0, drawDepth_ = 0;
  unsigned resolveFbo_ = 0, resolveColor_ = 0;
  unsigned depthFbo_ = 0, depthSave_ = 0;
  std::string version_, renderer_;
};

}  // namespace spacearm::graphics::render
