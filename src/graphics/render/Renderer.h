// Draws scenes through an OffscreenContext: lit solids, ghosts, segments, grid; one or more views.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "graphics/raster/Image.h"
#include "graphics/render/Camera.h"
#include "graphics/render/Scene.h"

namespace spacearm::graphics::render {

class OffscreenContext;

// A rectangle of the frame in pixels, top-left origin.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

// One scene seen by one camera in one rectangle of the frame (side-by-side frames).
struct View {
  const Scene* scene = nullptr;
  Camera camera;
  Viewport viewport;
};

// Owns its OSMesa context; render() makes it current on the calling thread, so use one Renderer
// from one thread at a time (several Renderers may coexist).
class Renderer {
 public:
  // A width x height frame with the given MSAA samples (1 = none), drawn at `supersample` device
  // pixels a side per frame pixel (1 to 4) and averaged down to the frame: 2 with 1 sample
  // antialiases like 4x MSAA, at a fraction of llvmpipe's multisampling cost. Line widths and
  // the curved shapes' detail are in frame pixels either way. Throws RenderError.
  Renderer(int width, int height, int samples = 4, int supersample = 1);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Makes the frame width x height; the context, its shaders and meshes are kept (the
  // framebuffers grow when the frame does not fit them). Throws RenderError.
  void resize(int width, int height);

  int width() const;
  int height() const;
  int samples() const;      // as granted
  int supersample() const;  // device pixels a side per frame pixel
  const std::string& glRenderer() const;
  const std::string& glVersion() const;

  // The whole frame from one camera.
  raster::Image render(const Scene& scene, const Camera& camera);
  // Several views in one frame; pixels outside every viewport are the first scene's background.
  raster::Image render(const std::vector<View>& views);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The step of the floor grid the renderer draws for this scene, camera and image size (0 when the
// grid is off), e.g. to say "grid 0.5 m" in a caption.
double gridSpacing(const Scene& scene, const Camera& camera, int width, int height);

// n equal viewports side by side across a width x height frame, gap pixels between them.
std::vector<Viewport> sideBySide(int width, int height, int n, int gap);

}  // namespace spacearm::graphics::render
