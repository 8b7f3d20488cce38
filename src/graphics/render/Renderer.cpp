// The GL drawing of scenes: opaque pass, floor grid, ghost groups as single blended layers.
#include "graphics/render/Renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "graphics/render/DepthRange.h"
#include "graphics/render/Downsample.h"
#include "graphics/render/GlApi.h"
#include "graphics/render/GridLayout.h"
#include "graphics/render/Meshes.h"
#include "graphics/render/OffscreenContext.h"
#include "graphics/render/RenderError.h"
#include "graphics/render/Shaders.h"

namespace spacearm::graphics::render {

namespace {

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
};

struct LineVertex {
  float clip[4];
  float color[4];
};

}  // namespace

struct Renderer::Impl {
  OffscreenContext ctx;
  const detail::GlApi& gl;
  GLuint solidProgram = 0, lineProgram = 0;
  GLint uModel = -1, uViewProj = -1, uNormalMat = -1, uColor = -1, uToLight = -1, uLight = -1,
        uEye = -1, uToEye = -1, uPerspective = -1;
  std::map<std::pair<Shape, int>, GpuMesh> unitMeshes;
  GLuint lineVao = 0, lineVbo = 0;

  int scale;  // device pixels per frame pixel along each side (supersampling)

  Impl(int w, int h, int samples, int supersample)
      : ctx(checkedScale(supersample) * w, supersample * h, samples),
        gl(ctx.gl()),
        scale(supersample) {
    ctx.bindForDrawing();
    solidProgram = render::solidProgram(gl);
    lineProgram = render::lineProgram(gl);
    uModel = gl.GetUniformLocation(solidProgram, "uModel");
    uViewProj = gl.GetUniformLocation(solidProgram, "uViewProj");
    uNormalMat = gl.GetUniformLocation(solidProgram, "uNormalMat");
    uColor = gl.GetUniformLocation(solidProgram, "uColor");
    uToLight = gl.GetUniformLocation(solidProgram, "uToLight");
    uLight = gl.GetUniformLocation(solidProgram, "uLight");
    uEye = gl.GetUniformLocation(solidProgram, "uEye");
    uToEye = gl.GetUniformLocation(solidProgram, "uToEye");
    uPerspective = gl.GetUniformLocation(solidProgram, "uPerspective");
    unitMeshes[{Shape::Box, 0}] = upload(unitMesh(Shape::Box));
    for (Shape s : {Shape::Cylinder, Shape::Sphere, Shape::Cone}) {
      for (int level = 0; level < kMeshLevels; ++level) {
        unitMeshes[{s, level}] = upload(unitMesh(s, level));
      }
    }
    gl.GenVertexArrays(1, &lineVao);
    gl.GenBuffers(1, &lineVbo);
    gl.BindVertexArray(lineVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, lineVbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                           reinterpret_cast<const void*>(offsetof(LineVertex, color)));
    gl.BindVertexArray(0);
    const GLenum err = gl.GetError();
    if (err != GL_NO_ERROR) {
      throw RenderError(std::string("OSMesa renderer: setting up shaders and meshes failed with ") +
                        detail::glErrorName(err));
    }
  }

  static int checkedScale(int supersample) {
    if (supersample < 1 || supersample > 4)
      throw RenderError("Renderer: supersampling must be 1 to 4 device pixels a side");
    return supersample;
  }

  GpuMesh upload(const TriangleMesh& m) {
    if (m.normals.size() != m.positions.size()) {
      throw RenderError("Renderer: a mesh needs one normal per position");
    }
    for (std::uint32_t i : m.indices) {
      if (i >= m.positions.size()) throw RenderError("Renderer: a mesh index is out of range");
    }
    std::vector<float> data;
    data.reserve(m.positions.size() * 6);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      for (int k = 0; k < 3; ++k) data.push_back(m.positions[i][k]);
      for (int k = 0; k < 3; ++k) data.push_back(m.normals[i][k]);
    }
    GpuMesh g;
    g.count = static_cast<GLsizei>(m.indices.size());
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(1, &g.vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                  data.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &g.ebo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                  m.indices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.BindVertexArray(0);
    return g;
  }

  void release(GpuMesh& g) {
    gl.DeleteBuffers(1, &g.vbo);
    gl.DeleteBuffers(1, &g.ebo);
    gl.DeleteVertexArrays(1, &g.vao);
    g = GpuMesh{};
  }

  // --- one view -------------------------------------------------------------------------------

  struct ViewState {
    Eigen::Matrix4d viewProj;
    int vpWidth, vpHeight;  // device pixels
    double scale;           // device pixels per frame pixel
    const Camera* camera;
    // Pixels per world unit at a point (for the level of detail of curved shapes).
    double pixelsPerUnit(const Eigen::Vector3d& p) const {
      if (camera->projection == Projection::Orthographic) {
        return vpHeight / scale / (2 * camera->halfHeight);
      }
      const double depth = std::max((p - camera->eye).dot(camera->forward()), camera->nearPlane);
      return vpHeight / scale / (2 * std::tan(camera->fovYDeg * EIGEN_PI / 360.0) * depth);
    }
  };

  void setSolidUniforms(const Scene& scene, const Camera& cam, const ViewState& vs) {
    gl.UseProgram(solidProgram);
    const Eigen::Matrix4f vp = vs.viewProj.cast<float>();
    gl.UniformMatrix4fv(uViewProj, 1, GL_FALSE, vp.data());
    const Eigen::Vector3f l = scene.lighting.toLight.normalized().cast<float>();
    gl.Uniform3f(uToLight, l.x(), l.y(), l.z());
    gl.Uniform4f(uLight, scene.lighting.ambient, scene.lighting.diffuse, scene.lighting.specular,
                 scene.lighting.shininess);
    const Eigen::Vector3f eye = cam.eye.cast<float>();
    const Eigen::Vector3f toEye = (-cam.forward()).cast<float>();
    gl.Uniform3f(uEye, eye.x(), eye.y(), eye.z());
    gl.Uniform3f(uToEye, toEye.x(), toEye.y(), toEye.z());
    gl.Uniform1i(uPerspective, cam.projection == Projection::Perspective ? 1 : 0);
  }

  void drawSolid(const Solid& s, const ViewState& vs,
                 std::map<const TriangleMesh*, GpuMesh>& frameMeshes) {
    const GpuMesh* g = nullptr;
    if (s.shape == Shape::Mesh) {
      if (!s.mesh) return;
      auto it = frameMeshes.find(s.mesh.get());
      if (it == frameMeshes.end()) it = frameMeshes.emplace(s.mesh.get(), upload(*s.mesh)).first;
      g = &it->second;
    } else if (s.shape == Shape::Box) {
      g = &unitMeshes.at({Shape::Box, 0});
    } else {
      // The largest radius of the scaled unit shape, in pixels.
      const Eigen::Matrix3d& L = s.transform.linear();
      const double radius = std::max(
          {L.col(0).norm(), L.col(2).norm(), s.shape == Shape::Sphere ? L.col(1).norm() : 0.0});
      const int level = meshLevelForRadius(radius * vs.pixelsPerUnit(s.transform.translation()));
      g = &unitMeshes.at({s.shape, level});
    }
    const Eigen::Matrix4f model = s.transform.matrix().cast<float>();
    const Eigen::Matrix3d lin = s.transform.linear();
    const double det = lin.determinant();
    if (std::abs(det) < 1e-300) return;  // degenerate: nothing to see
    const Eigen::Matrix3f normalMat = lin.inverse().transpose().cast<float>();
    gl.UniformMatrix4fv(uModel, 1, GL_FALSE, model.data());
    gl.UniformMatrix3fv(uNormalMat, 1, GL_FALSE, normalMat.data());
    gl.Uniform4f(uColor, s.color.x(), s.color.y(), s.color.z(), s.opacity);
    gl.FrontFace(det < 0 ? GL_CW : GL_CCW);
    if (s.twoSided || s.wireframe) {
      gl.Disable(GL_CULL_FACE);
    } else {
      gl.Enable(GL_CULL_FACE);
    }
    gl.PolygonMode(GL_FRONT_AND_BACK, s.wireframe ? GL_LINE : GL_FILL);
    gl.BindVertexArray(g->vao);
    gl.DrawElements(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, nullptr);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  // Screen-space quads (two triangles) for segments of a given pixel width, square caps.
  void appendSegment(std::vector<LineVertex>& out, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Color& c, float opacity, float widthPx,
                     const ViewState& vs) {
    const Eigen::Vector4d ca = vs.viewProj * a.homogeneous();
    const Eigen::Vector4d cb = vs.viewProj * b.homogeneous();
    if (ca.w() <= 1e-9 || cb.w() <= 1e-9) return;  // behind a perspective eye
    const Eigen::Vector2d half(vs.vpWidth / 2.0, vs.vpHeight / 2.0);
    const Eigen::Vector2d pa = (ca.head<2>() / ca.w()).cwiseProduct(half);
    const Eigen::Vector2d pb = (cb.head<2>() / cb.w()).cwiseProduct(half);
    Eigen::Vector2d d = pb - pa;
    const double len = d.norm();
    d = len > 1e-9 ? Eigen::Vector2d(d / len) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d n(-d.y(), d.x());
    const double hw = widthPx * vs.scale / 2.0;  // widths are in frame pixels
    auto vertex = [&](const Eigen::Vector4d& clip, double along, double side) {
      const Eigen::Vector2d offPx = d * along * hw + n * side * hw;
      const Eigen::Vector2d offNdc = offPx.cwiseQuotient(half);
      LineVertex v;
      v.clip[0] = static_cast<float>(clip.x() + offNdc.x() * clip.w());
      v.clip[1] = static_cast<float>(clip.y() + offNdc.y() * clip.w());
      v.clip[2] = static_cast<float>(clip.z());
      v.clip[3] = static_cast<float>(clip.w());
      v.color[0] = c.x();
      v.color[1] = c.y();
      v.color[2] = c.z();
      v.color[3] = opacity;
      return v;
    };
    const LineVertex a0 = vertex(ca, -1, -1), a1 = vertex(ca, -1, 1);
    const LineVertex b0 = vertex(cb, 1, -1), b1 = vertex(cb, 1, 1);
    out.insert(out.end(), {a0, b0, b1, a0, b1, a1});
  }

  void drawLines(const std::vector<LineVertex>& verts) {
    if (verts.empty()) return;
    gl.UseProgram(lineProgram);
    gl.BindVertexArray(lineVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, lineVbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(LineVertex)),
                  verts.data(), GL_STREAM_DRAW);
    gl.Disable(GL_CULL_FACE);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(verts.size()));
  }

  std::vector<LineVertex> gridLines(const Scene& scene, const ViewState& vs) {
    std::vector<LineVertex> out;
    const Grid& g = scene.grid;
    if (!g.enabled) return out;
    const GridLayout layout = gridLayout(scene, vs.viewProj);
    if (layout.region.empty()) return out;
    const Bounds& region = layout.region;
    const double step = layout.step;
    const int a = layout.a, b = layout.b;
    const long i0 = static_cast<long>(std::floor(region.min[a] / step));
    const long i1 = static_cast<long>(std::ceil(region.max[a] / step));
    const long j0 = static_cast<long>(std::floor(region.min[b] / step));
    const long j1 = static_cast<long>(std::ceil(region.max[b] / step));
    const double a0 = i0 * step, a1 = i1 * step, b0 = j0 * step, b1 = j1 * step;
    // A point of the plane from its coordinates along a and b.
    auto at = [&](double u, double v) {
      Eigen::Vector3d p;
      p[a] = u;
      p[b] = v;
      p[layout.n] = layout.offset;
      return p;
    };
    const int major = std::max(1, g.majorEvery);
    // Minor lines first, then major, then axes, so that darker lines lie on top.
    for (int pass = 0; pass < 3; ++pass) {
      for (long i = i0; i <= i1; ++i) {
        const int kind = i == 0 && g.axes ? 2 : (i % major == 0 ? 1 : 0);
        if (kind != pass) continue;
        const Color& c = kind == 2 ? g.axis : (kind == 1 ? g.major : g.minor);
        appendSegment(out, at(i * step, b0), at(i * step, b1), c, 1.0f,
                      kind == 2 ? 1.5f * g.widthPx : g.widthPx, vs);
      }
      for (long j = j0; j <= j1; ++j) {
        const int kind = j == 0 && g.axes ? 2 : (j % major == 0 ? 1 : 0);
        if (kind != pass) continue;
        const Color& c = kind == 2 ? g.axis : (kind == 1 ? g.major : g.minor);
        appendSegment(out, at(a0, j * step), at(a1, j * step), c, 1.0f,
                      kind == 2 ? 1.5f * g.widthPx : g.widthPx, vs);
      }
    }
    return out;
  }

  using FrameMeshes = std::map<const TriangleMesh*, GpuMesh>;

  static bool isGhost(const Solid& s) { return s.opacity < 1.0f && s.opacity > 0.0f; }

  // The view's viewport and scissor, cleared to its background (unless `cleared`: the frame's
  // clear did it); its projection.
  ViewState beginView(const View& view, bool cleared) {
    const Scene& scene = *view.scene;
    const Viewport& r = view.viewport;
    const int H = ctx.height();
    gl.Viewport(r.x, H - r.y - r.height, r.width, r.height);
    gl.Scissor(r.x, H - r.y - r.height, r.width, r.height);
    gl.Enable(GL_SCISSOR_TEST);
    if (!cleared) {
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      gl.DepthMask(GL_TRUE);
      gl.StencilMask(0xFF);
      gl.ClearColor(scene.background.x(), scene.background.y(), scene.background.z(), 1.0f);
      gl.ClearDepth(1.0);
      gl.ClearStencil(0);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }

    ViewState vs;
    vs.vpWidth = r.width;
    vs.vpHeight = r.height;
    vs.scale = scale;
    vs.camera = &view.camera;
    vs.viewProj = view.camera.projectionMatrix(static_cast<double>(r.width) / r.height) *
                  view.camera.viewMatrix();
    return vs;
  }

  // 1. Opaque solids and segments; the translucent segments are returned for step 4.
  std::vector<LineVertex> drawOpaque(const Scene& scene, const Camera& camera, const ViewState& vs,
                                     FrameMeshes& frameMeshes) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_BLEND);
    gl.CullFace(GL_BACK);
    setSolidUniforms(scene, camera, vs);
    for (const Solid& s : scene.solids) {
      if (s.opacity >= 1.0f) drawSolid(s, vs, frameMeshes);
    }
    std::vector<LineVertex> opaqueLines, ghostLines;
    for (const Segment& s : scene.segments) {
      appendSegment(s.opacity >= 1.0f ? opaqueLines : ghostLines, s.a, s.b, s.color,
                    std::min(1.0f, s.opacity), s.widthPx, vs);
    }
    drawLines(opaqueLines);
    return ghostLines;
  }

  // 2. The floor grid: depth-tested against the solids, writing no depth.
  void drawGrid(const Scene& scene, const ViewState& vs) {
    gl.DepthMask(GL_FALSE);
    gl.DepthFunc(GL_LEQUAL);
    drawLines(gridLines(scene, vs));
  }

  // The ghost groups of the scene, ascending.
  static std::vector<int> ghostGroups(const Scene& scene) {
    std::vector<int> groups;
    for (const Solid& s : scene.solids) {
      if (isGhost(s)) groups.push_back(s.ghostGroup);
    }
    std::sort(groups.begin(), groups.end());
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    return groups;
  }

  // Before each later group the depth of the opaque solids alone is restored, unless every
  // solid of the group lies in front of every solid of the earlier groups: their depth cannot
  // hide it then, and the depth test gives what it would against the opaque depth. (So an
  // overlay's lifted DEM ghost costs no depth copies, about 7 ms a frame.)
  static std::vector<bool> depthRestores(const Scene& scene, const std::vector<int>& groups,
                                         const ViewState& vs) {
    std::vector<bool> restore(groups.size(), false);
    constexpr double kMargin = 1e-4;  // window depth; above the polygon offset's few ulps
    double earlier_min = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < groups.size(); ++k) {
      std::vector<const Solid*> members;
      for (const Solid& s : scene.solids)
        if (isGhost(s) && s.ghostGroup == groups[k]) members.push_back(&s);
      const std::optional<DepthRange> r = depthRange(members, vs.viewProj);
      if (k > 0) restore[k] = !r || !(r->max + kMargin < earlier_min);
      earlier_min = r ? std::min(earlier_min, r->min) : -std::numeric_limits<double>::infinity();
    }
    return restore;
  }

  void drawGroupSolids(const Scene& scene, int group, const ViewState& vs,
                       FrameMeshes& frameMeshes) {
    for (const Solid& s : scene.solids) {
      if (isGhost(s) && s.ghostGroup == group) drawSolid(s, vs, frameMeshes);
    }
  }

  // One ghost group: a depth-only pass, then a colour pass with LEQUAL that blends each sample
  // once: the stencil, below `ref` where this group has not drawn yet, is set to it where it has
  // (so the groups of a view, numbered 1, 2, ..., need no stencil clear between them).
  void drawGhostGroup(const Scene& scene, int group, int ref, const Camera& camera,
                      const ViewState& vs, FrameMeshes& frameMeshes) {
    setSolidUniforms(scene, camera, vs);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
    drawGroupSolids(scene, group, vs, frameMeshes);
    gl.StencilMask(0xFF);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_GREATER, ref, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    gl.Enable(GL_BLEND);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_FALSE);
    gl.DepthFunc(GL_LEQUAL);
    drawGroupSolids(scene, group, vs, frameMeshes);
    gl.Disable(GL_STENCIL_TEST);
  }

  // 3. Ghosts, group by group. A depth-only pass then a colour pass with LEQUAL makes each
  // sample take only the group's nearest surface; the stencil lets it blend once even where
  // two surfaces of the group tie in depth (where they intersect). The polygon offset keeps a
  // ghost behind an opaque surface it coincides with (a desired pose equal to the actual one).
  void drawGhosts(const Scene& scene, const Camera& camera, const ViewState& vs,
                  FrameMeshes& frameMeshes) {
    const std::vector<int> groups = ghostGroups(scene);
    if (groups.empty()) return;
    const std::vector<bool> restore = depthRestores(scene, groups, vs);
    const bool save = std::find(restore.begin(), restore.end(), true) != restore.end();
    if (save) ctx.saveDepth();
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 8.0f);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    int ref = 0;  // the view's clear left the stencil at 0
    for (std::size_t k = 0; k < groups.size(); ++k) {
      if (restore[k]) {
        gl.DepthMask(GL_TRUE);
        ctx.restoreDepth();
      }
      if (++ref > 255) {  // the stencil's 8 bits are used up: start again from 0
        gl.StencilMask(0xFF);
        gl.ClearStencil(0);
        gl.Clear(GL_STENCIL_BUFFER_BIT);
        ref = 1;
      }
      drawGhostGroup(scene, groups[k], ref, camera, vs, frameMeshes);
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }

  // 4. Translucent segments, blended, writing no depth.
  void drawTranslucentLines(const std::vector<LineVertex>& ghostLines) {
    if (ghostLines.empty()) return;
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.DepthMask(GL_FALSE);
    gl.DepthFunc(GL_LEQUAL);
    drawLines(ghostLines);
  }

  // The state every view starts from, and this view's meshes freed.
  void endView(FrameMeshes& frameMeshes) {
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.BindVertexArray(0);
    for (auto& kv : frameMeshes) release(kv.second);
  }

  void drawView(const View& view, bool cleared) {
    const ViewState vs = beginView(view, cleared);
    FrameMeshes frameMeshes;
    const std::vector<LineVertex> ghostLines =
        drawOpaque(*view.scene, view.camera, vs, frameMeshes);
    drawGrid(*view.scene, vs);
    drawGhosts(*view.scene, view.camera, vs, frameMeshes);
    drawTranslucentLines(ghostLines);
    endView(frameMeshes);
  }

  int frameWidth() const { return ctx.width() / scale; }
  int frameHeight() const { return ctx.height() / scale; }

  raster::Image render(const std::vector<View>& frame_views) {
    if (frame_views.empty()) throw RenderError("Renderer::render: no views");
    for (const View& v : frame_views) {
      if (v.scene == nullptr) throw RenderError("Renderer::render: a view has no scene");
      const Viewport& r = v.viewport;
      if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x + r.width > frameWidth() ||
          r.y + r.height > frameHeight()) {
        throw RenderError("Renderer::render: a viewport lies outside the " +
                          std::to_string(frameWidth()) + "x" + std::to_string(frameHeight()) +
                          " frame");
      }
    }
    // The views in device pixels.
    std::vector<View> views = frame_views;
    for (View& v : views)
      v.viewport = {v.viewport.x * scale, v.viewport.y * scale, v.viewport.width * scale,
                    v.viewport.height * scale};
    ctx.bindForDrawing();
    while (gl.GetError() != GL_NO_ERROR) {
    }
    // The pixels outside every view, in the first scene's background. When the first view fills
    // the frame, the whole buffers are cleared for it: llvmpipe clears them tile by tile as it
    // draws, where a clear of part of them (scissored) is a quad drawn like any other. A frame
    // smaller than the buffers is otherwise cleared alone (the rest is never read).
    const Viewport& first = views.front().viewport;
    const bool fills =
        first.x == 0 && first.y == 0 && first.width == ctx.width() && first.height == ctx.height();
    const bool part = ctx.width() < ctx.bufferWidth() || ctx.height() < ctx.bufferHeight();
    if (part && !fills) {
      gl.Scissor(0, 0, ctx.width(), ctx.height());
      gl.Enable(GL_SCISSOR_TEST);
    } else {
      gl.Disable(GL_SCISSOR_TEST);
    }
    const Color& bg = views.front().scene->background;
    gl.ClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.StencilMask(0xFF);
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    for (std::size_t i = 0; i < views.size(); ++i) drawView(views[i], i == 0 && fills);
    gl.Disable(GL_SCISSOR_TEST);
    const GLenum err = gl.GetError();
    if (err != GL_NO_ERROR) {
      throw RenderError(std::string("OSMesa renderer: drawing failed with ") +
                        detail::glErrorName(err));
    }
    if (scale == 1) return ctx.resolveAndRead();
    return readDownsampled(ctx, scale);
  }
};

Renderer::Renderer(int width, int height, int samples, int supersample)
    : impl_(std::make_unique<Impl>(width, height, samples, supersample)) {}

Renderer::~Renderer() = default;

void Renderer::resize(int width, int height) {
  impl_->ctx.resize(impl_->scale * width, impl_->scale * height);
}

int Renderer::width() const {
  return impl_->frameWidth();
}
int Renderer::height() const {
  return impl_->frameHeight();
}
int Renderer::supersample() const {
  return impl_->scale;
}
int Renderer::samples() const {
  return impl_->ctx.samples();
}
const std::string& Renderer::glRenderer() const {
  return impl_->ctx.glRenderer();
}
const std::string& Renderer::glVersion() const {
  return impl_->ctx.glVersion();
}

raster::Image Renderer::render(const Scene& scene, const Camera& camera) {
  View v;
  v.scene = &scene;
  v.camera = camera;
  v.viewport = Viewport{0, 0, width(), height()};
  return impl_->render({v});
}

raster::Image Renderer::render(const std::vector<View>& views) {
  return impl_->render(views);
}

double gridSpacing(const Scene& scene, const Camera& camera, int width, int height) {
  if (!scene.grid.enabled) return 0;
  const Eigen::Matrix4d viewProj =
      camera.projectionMatrix(static_cast<double>(width) / height) * camera.viewMatrix();
  return gridLayout(scene, viewProj).step;
}

std::vector<Viewport> sideBySide(int width, int height, int n, int gap) {
  if (n < 1) throw RenderError("sideBySide: need at least one viewport");
  const int w = (width - gap * (n - 1)) / n;
  if (w < 1 || height < 1) throw RenderError("sideBySide: the frame is too small");
  std::vector<Viewport> out;
  for (int i = 0; i < n; ++i) out.push_back(Viewport{i * (w + gap), 0, w, height});
  return out;
}

}  // namespace spacearm::graphics::render
