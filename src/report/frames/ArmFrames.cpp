// Posing the two plants from trace rows, one framing for the whole run, and the frame outputs.
#include "report/frames/ArmFrames.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/AtomicFile.h"
#include "graphics/plot/Fonts.h"
#include "graphics/raster/Font.h"
#include "graphics/raster/Png.h"
#include "graphics/raster/Text.h"
#include "graphics/render/Animation.h"
#include "graphics/render/Caption.h"
#include "graphics/render/Compose.h"
#include "graphics/render/Filmstrip.h"
#include "graphics/render/Renderer.h"
#include "graphics/render/RendererCache.h"
#include "graphics/render/SimbodyScene.h"
#include "graphics/render/Views.h"
#include "model/JointNumbering.h"
#include "plant/Plant.h"

namespace spacearm::report {

namespace {

// The share of its distance from a perspective eye the overlay's ghost keeps: in front of the
// links it lies along (which keep all of theirs), and beyond the near plane, which the framing
// puts at half the nearest content's distance.
constexpr double kPerspectiveGhostDistance = 0.6;

using graphics::raster::Image;
using graphics::raster::Rgba8;
using graphics::render::Color;
using graphics::render::Scene;

// The plants are only posed, never integrated: no torque.
class NoTorque : public plant::JointDrive {
 public:
  void evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                Eigen::VectorXd& dz) const override {
    tau = Eigen::VectorXd::Zero(in.q.size());
    dz.resize(0);
  }
};

const Color kComMarker(0.42f, 0.16f, 0.36f);  // darker than the bodies' COM spheres
const Rgba8 kGap{214, 217, 222, 255};
const Rgba8 kTitle{52, 54, 60, 255};
const Rgba8 kLegend{98, 101, 110, 255};
constexpr int kTileGapPx = 4;  // between the stacked views of a filmstrip tile

// One group of k = 2 .. n+1 columns "<prefix><k>": all present (their indices), none (empty), or
// some (an error naming the first missing one).
std::vector<int> jointColumns(const sim::Trace& trace, const std::string& prefix, int n,
                              bool required) {
  std::vector<int> idx;
  std::string missing;
  for (int k = 2; k <= n + 1; ++k) {
    const std::string name = prefix + std::to_string(k);
    const int i = trace.indexOf(name);
    if (i < 0 && missing.empty()) missing = name;
    idx.push_back(i);
  }
  if (missing.empty()) return idx;
  const bool none = std::all_of(idx.begin(), idx.end(), [](int i) { return i < 0; });
  if (none && !required) return {};
  throw std::invalid_argument("ArmFrames: the trace has no column \"" + missing +
                              "\" (the model has " + std::to_string(n) + " arm joints: " + prefix +
                              "2 .. " + prefix + std::to_string(n + 1) + " are needed)");
}

int requiredColumn(const sim::Trace& trace, const std::string& name) {
  const int i = trace.indexOf(name);
  if (i < 0) throw std::invalid_argument("ArmFrames: the trace has no column \"" + name + "\"");
  return i;
}

// The trace's columns ArmFrames reads (indices); tau and qd empty when absent (or not asked).
struct TraceColumns {
  int t = -1, qw = -1, qx = -1, qy = -1, qz = -1;
  std::vector<int> q, tau, qd;
  std::string torque_symbol;  // of the torque columns read: "u" (the controller's) or "τ"
};

// A point from its coordinates along axes a and b of a plane normal to axis n at offset.
Eigen::Vector3d inPlane(int n, double offset, double u, double v) {
  Eigen::Vector3d p;
  p[(n + 1) % 3] = u;
  p[(n + 2) % 3] = v;
  p[n] = offset;
  return p;
}

// C0 (or the DEM pivot): a circle with a cross through it in the plane normal to world axis n
// at `offset` along it (the origin's projection onto that plane), above every solid.
void addComMarker(Scene& scene, int n, double offset) {
  const double r = 0.085, arm = 0.15;
  const Eigen::Vector3d c = inPlane(n, offset, 0, 0);
  scene.addSegment(c - inPlane(n, 0, arm, 0), c + inPlane(n, 0, arm, 0), kComMarker, 2.0f);
  scene.addSegment(c - inPlane(n, 0, 0, arm), c + inPlane(n, 0, 0, arm), kComMarker, 2.0f);
  const int count = 32;
  for (int i = 0; i < count; ++i) {
    const double a0 = 2 * EIGEN_PI * i / count, a1 = 2 * EIGEN_PI * (i + 1) / count;
    scene.addSegment(c + r * inPlane(n, 0, std::cos(a0), std::sin(a0)),
                     c + r * inPlane(n, 0, std::cos(a1), std::sin(a1)), kComMarker, 2.0f);
  }
}

// The world axis a view looks most along (z on ties): the grid's plane is normal to it.
int mainAxis(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.cwiseAbs();
  int n = 2;
  for (int k : {0, 1})
    if (d[k] > d[n] + 1e-9) n = k;
  return n;
}

}  // namespace

struct ArmFrames::Impl {
  ArmFrameOptions opt;
  int n = 0;  // arm joints
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, tau;
  std::string torqueSymbol = "τ";
  std::vector<Eigen::Quaterniond> attitude;

  std::unique_ptr<plant::Plant> ff, dem;
  mutable SimTK::State ffState, demState;
  std::unique_ptr<graphics::raster::Font> font;
  // The renderers of the frames and of the filmstrip tiles: the caller's, or our own.
  std::unique_ptr<graphics::render::RendererCache> ownRenderers;
  graphics::render::RendererCache* renderers = nullptr;

  graphics::render::Bounds motion;    // every pose of both systems, with the markers
  bool planar = false;                // planarMotion
  graphics::render::Framing framing;  // the view's direction, up and projection
  bool planView = true;               // topView: the lighting of the scenes is left as it is
  Eigen::Vector3d toLight = Eigen::Vector3d::UnitZ();  // other views: from the camera's side
  // The grid's and the marker's planes: normal to world axis gridAxis, at these offsets.
  int gridAxis = 2;
  double markerOffset = 0, gridOffset = 0, gridStep = 0;
  graphics::render::Camera camera;      // a view of the frame
  graphics::render::Camera tileCamera;  // a view of a filmstrip tile

  // Overlay: the DEM ghost's shift towards the camera above the free-floating system.
  Eigen::Vector3d lift = Eigen::Vector3d::Zero();
  int jointsPerLine = 0;  // of the caption (captionJointsPerLine)

  // The construction's steps, in this order.
  TraceColumns findColumns(const sim::Trace& trace) const;
  void readRows(const sim::Trace& trace, const TraceColumns& columns);
  void makeSystems(const model::ManipulatorParameters& params);
  void chooseView(const model::ManipulatorParameters& params);
  void frameTheRun();

  bool desired() const { return !qd.empty(); }
  bool sideBySide() const { return opt.side_by_side; }
  int frameWidth() const { return sideBySide() ? 2 * opt.width + opt.gap_px : opt.width; }

  // The posed system's decorations; with a ghost of the desired pose when there is one.
  Scene systemScene(const plant::Plant& p, SimTK::State& s, std::size_t row) const {
    p.setPose(s, q[row], attitude[row]);
    Scene scene = graphics::render::sceneFromSystem(p.system(), s);
    if (desired()) {
      p.setPose(s, qd[row], attitude[row]);
      graphics::render::GhostStyle g;
      g.opacity = opt.desired_opacity;
      g.tint = true;
      g.tintMix = 0.45f;
      g.group = 1;
      scene = graphics::render::overlay(scene, graphics::render::sceneFromSystem(p.system(), s), g);
    }
    return scene;
  }

  // What view 0 and (side by side) view 1 show for a row.
  // `view`: the camera the scenes are drawn with (an overlay's ghost is lifted towards it).
  std::vector<Scene> scenes(std::size_t row, bool decorated = true,
                            const graphics::render::Camera* view = nullptr) const {
    std::vector<Scene> out;
    Scene a = systemScene(*ff, ffState, row);
    Scene b = systemScene(*dem, demState, row);
    if (sideBySide()) {
      out.push_back(std::move(a));
      out.push_back(std::move(b));
    } else {
      // The DEM's own solids as a second ghost group (its desired ghost is left out: the
      // free-floating one shows the desired pose).
      graphics::render::GhostStyle g;
      g.opacity = opt.dem_ghost_opacity;
      g.group = 2;
      Scene ghost = b;
      ghost.solids.erase(
          std::remove_if(ghost.solids.begin(), ghost.solids.end(),
                         [](const graphics::render::Solid& s) { return s.opacity < 1; }),
          ghost.solids.end());
      // Lifted towards the camera without moving its pixels, so that it is seen over the
      // free-floating links it lies along, not hidden by them: along the view in an
      // orthographic camera, along each point's own ray (scaled about the eye) in perspective.
      if (view && view->projection == graphics::render::Projection::Perspective) {
        const Eigen::Affine3d towards_eye = Eigen::Translation3d(view->eye) *
                                            Eigen::Scaling(kPerspectiveGhostDistance) *
                                            Eigen::Translation3d(-view->eye);
        for (graphics::render::Solid& s : ghost.solids) s.transform = towards_eye * s.transform;
      } else {
        for (graphics::render::Solid& s : ghost.solids) s.transform.pretranslate(lift);
      }
      out.push_back(graphics::render::overlay(a, ghost, g));
    }
    if (decorated) {
      for (Scene& s : out) {
        if (opt.show_com) addComMarker(s, gridAxis, markerOffset);
        s.grid.normal = gridAxis;
        s.grid.offset = gridOffset;
        s.grid.spacing = gridStep;
        if (!planView) s.lighting.toLight = toLight;
      }
    }
    return out;
  }

  graphics::render::Renderer& frameRenderer() const {
    return renderers->get(frameWidth(), opt.height, opt.samples, opt.supersample);
  }

  std::vector<graphics::render::Viewport> frameViewports() const {
    if (!sideBySide()) return {graphics::render::Viewport{0, 0, opt.width, opt.height}};
    return {graphics::render::Viewport{0, 0, opt.width, opt.height},
            graphics::render::Viewport{opt.width + opt.gap_px, 0, opt.width, opt.height}};
  }

  std::vector<std::string> titles() const {
    if (sideBySide()) return {"Free-floating system", "DEM (pivot at C₀)"};
    return {"Free-floating system, DEM as green ghost"};
  }

  // What the marks mean: the C0 marker, then the desired ghost and the grid step.
  std::vector<std::string> legend() const {
    std::vector<std::string> lines;
    if (opt.show_com) {
      lines.push_back(sideBySide() ? "⊕ C₀ (system centre of mass) / DEM pivot"
                                   : "⊕ C₀ = DEM pivot");
    }
    std::string second = desired() ? "faint: desired pose" : "";
    if (gridStep > 0) {
      second += std::string(second.empty() ? "" : "    ") + "grid " +
                graphics::render::formatFixed(gridStep, gridStep < 0.1 ? 2 : 1) + " m";
    }
    if (!second.empty()) lines.push_back(second);
    return lines;
  }

  static std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += (s.empty() ? "" : "    ") + l;
    return s;
  }

  // The width addCaption's columns take, from the left edge.
  double captionWidth(const std::vector<std::string>& lines) const {
    const graphics::render::CaptionStyle cs;
    return cs.paddingX + graphics::render::captionTextWidth(lines, *font, cs);
  }

  // The caption's joints per line: chosen once, from the widest value each column shows over
  // the run, so that every frame has the same lines (and so the same size).
  int captionJointsPerLine() const {
    graphics::render::FrameStatus widest;
    widest.torqueSymbol = torqueSymbol;
    widest.time = -std::max(std::abs(t.front()), std::abs(t.back()));
    for (int k = 0; k < n; ++k) {
      widest.jointLabels.push_back(model::jointLabel(k));
      double qMax = 0, tauMax = 0;
      for (std::size_t r = 0; r < t.size(); ++r) {
        qMax = std::max(qMax, std::abs(q[r](k)));
        if (!tau.empty() && std::isfinite(tau[r](k)))
          tauMax = std::max(tauMax, std::abs(tau[r](k)));
      }
      widest.jointAngles.push_back(-qMax);
      if (!tau.empty()) widest.torques.push_back(-tauMax);
    }
    return graphics::render::statusJointsPerLine(widest, *font, frameWidth());
  }

  Image render(std::size_t row) const {
    if (row >= t.size()) {
      throw std::out_of_range("ArmFrames: row " + std::to_string(row) + " of a trace of " +
                              std::to_string(t.size()) + " rows");
    }
    const std::vector<Scene> sc = scenes(row, true, &camera);
    const auto vps = frameViewports();
    std::vector<graphics::render::View> views;
    for (std::size_t i = 0; i < sc.size(); ++i)
      views.push_back(graphics::render::View{&sc[i], camera, vps[i]});
    Image img = frameRenderer().render(views);
    if (sideBySide()) graphics::raster::fillRect(img, opt.width, 0, opt.gap_px, opt.height, kGap);
    if (opt.titles) {
      // The title of each view in its top-left corner (as drawViewTitles places them).
      const double size = 15;
      const graphics::raster::TextMetrics tm = graphics::raster::measureText(*font, "Hg", size);
      std::vector<graphics::raster::TextItem> items;
      const auto names = titles();
      for (std::size_t i = 0; i < vps.size(); ++i) {
        graphics::raster::TextItem it;
        it.text = names[i];
        it.style = {font.get(), size, graphics::raster::UnitRgba::of(kTitle)};
        it.x = vps[i].x + std::round(0.7 * size);
        it.baselineY = vps[i].y + std::round(0.5 * size + tm.ascent);
        items.push_back(it);
      }
      drawInBand(img, items, tm);
    }
    std::vector<std::string> lg = opt.titles ? legend() : std::vector<std::string>{};
    const double legendSize = 12;

    Image out = img;
    if (opt.caption) {
      graphics::render::FrameStatus st;
      st.time = t[row];
      for (int k = 0; k < n; ++k) st.jointLabels.push_back(model::jointLabel(k));
      st.jointAngles.assign(q[row].data(), q[row].data() + n);
      if (!tau.empty()) st.torques.assign(tau[row].data(), tau[row].data() + n);
      st.torqueSymbol = torqueSymbol;
      const std::vector<std::string> lines = graphics::render::statusLines(st, jointsPerLine);
      // addCaption's band, drawn under a one-row stand-in so that Cairo converts only the band
      // (drawing on the whole frame costs ~4 ms); the same pixels as addCaption(img, ...).
      const Image band = graphics::render::addCaption(
          Image(img.width(), 1, Rgba8{255, 255, 255, 255}), lines, *font);
      out = Image(img.width(), img.height() + band.height() - 1);
      graphics::raster::blit(out, img, 0, 0);
      graphics::raster::blit(out,
                             graphics::raster::crop(band, 0, 1, band.width(), band.height() - 1), 0,
                             img.height());
      // The legend right-aligned in the band, on the caption's baselines, when it fits there.
      if (lines.size() < lg.size()) lg = {joined(lg)};
      double legendWidth = 0;
      for (const auto& l : lg) {
        legendWidth =
            std::max(legendWidth, graphics::raster::measureText(*font, l, legendSize).width);
      }
      const graphics::render::CaptionStyle cs;
      if (!lg.empty() &&
          captionWidth(lines) + 2 * cs.columnGapPx + legendWidth + cs.paddingX <= out.width()) {
        const graphics::raster::TextMetrics cm =
            graphics::raster::measureText(*font, "Hg", cs.fontSizePx);
        const double top = img.height() + 1 + cs.paddingY;
        std::vector<graphics::raster::TextItem> items;
        for (std::size_t r = 0; r < lg.size(); ++r) {
          graphics::raster::TextItem it;
          it.text = lg[r];
          it.style = {font.get(), legendSize, graphics::raster::UnitRgba::of(kLegend)};
          it.align = graphics::raster::HAlign::Right;
          it.x = out.width() - cs.paddingX;
          it.baselineY = std::round(top + cm.ascent + r * cs.fontSizePx * cs.lineSpacing);
          items.push_back(it);
        }
        drawInBand(out, items, graphics::raster::measureText(*font, "Hg", legendSize));
        lg.clear();
      }
    }
    if (!lg.empty()) {  // in the first view's bottom-left corner
      graphics::raster::TextItem it;
      it.text = joined(lg);
      it.style = {font.get(), legendSize, graphics::raster::UnitRgba::of(kLegend)};
      it.x = vps[0].x + 10;
      it.baselineY = vps[0].y + vps[0].height - 10;
      drawInBand(out, {it}, graphics::raster::measureText(*font, "Hg", legendSize));
    }
    return out;
  }

  // Text on the band of the image its line occupies: Cairo then wraps (and converts) only that
  // band, not the whole frame (about 4 ms a call for a side-by-side frame).
  void drawInBand(Image& img, std::vector<graphics::raster::TextItem> items,
                  const graphics::raster::TextMetrics& m) const {
    if (items.empty()) return;
    double top = items.front().baselineY, bottom = top;
    for (const auto& it : items) {
      top = std::min(top, it.baselineY);
      bottom = std::max(bottom, it.baselineY);
    }
    const int y0 = std::max(0, static_cast<int>(std::floor(top - m.ascent)) - 2);
    const int y1 = std::min(img.height(), static_cast<int>(std::ceil(bottom + m.descent)) + 2);
    if (y1 <= y0) return;
    Image band = graphics::raster::crop(img, 0, y0, img.width(), y1 - y0);
    for (auto& it : items) it.baselineY -= y0;
    graphics::raster::drawText(band, items);
    graphics::raster::blit(img, band, 0, y0);
  }

  Image tile(std::size_t row) const {
    const int w = opt.tile_width, h = opt.tile_height;
    graphics::render::Renderer& tileRenderer =
        renderers->get(w, sideBySide() ? 2 * h + kTileGapPx : h, opt.samples, opt.supersample);
    const std::vector<Scene> sc = scenes(row, true, &tileCamera);
    std::vector<graphics::render::Viewport> vps{graphics::render::Viewport{0, 0, w, h}};
    if (sideBySide()) vps.push_back(graphics::render::Viewport{0, h + kTileGapPx, w, h});
    std::vector<graphics::render::View> views;
    for (std::size_t i = 0; i < sc.size(); ++i)
      views.push_back(graphics::render::View{&sc[i], tileCamera, vps[i]});
    Image img = tileRenderer.render(views);
    if (sideBySide()) {
      graphics::raster::fillRect(img, 0, h, w, kTileGapPx, kGap);
      graphics::render::drawViewTitles(img, vps, {"free-floating", "DEM"}, *font, 11, kLegend);
    }
    return img;
  }

  std::vector<std::size_t> rowsAt(int count) const {
    return graphics::render::nearestSamples(
        t, graphics::render::filmstripTimes(t.front(), t.back(), count));
  }
};

namespace {

void checkOptions(const ArmFrameOptions& o) {
  if (o.width < 16 || o.height < 16 || o.tile_width < 16 || o.tile_height < 16) {
    throw std::invalid_argument("ArmFrames: views and filmstrip tiles must be at least 16 x 16 px");
  }
  if (o.gap_px < 0) throw std::invalid_argument("ArmFrames: gap_px must not be negative");
}

// The number of arm joints of valid parameters.
int armJoints(const model::ManipulatorParameters& params) {
  const auto problems = model::validate(params);
  if (!problems.empty()) {
    throw std::invalid_argument("ArmFrames: invalid manipulator parameters: " + problems.front());
  }
  const int n = params.armLinkCount();
  if (n < 1) throw std::invalid_argument("ArmFrames: the manipulator has no arm joint");
  return n;
}

// Farther than any part of any pose reaches from C0.
double ghostLift(const model::ManipulatorParameters& params) {
  double reach = 0;
  for (const auto& b : params.bodies) reach += b.L.norm() + b.R.norm();
  return 2 * reach + 0.5;
}

}  // namespace

TraceColumns ArmFrames::Impl::findColumns(const sim::Trace& trace) const {
  if (trace.rowCount() == 0) throw std::invalid_argument("ArmFrames: the trace has no rows");
  TraceColumns c;
  c.t = requiredColumn(trace, "t");
  c.q = jointColumns(trace, "q", n, true);
  const std::string extra = "q" + model::jointLabel(n);
  if (trace.indexOf(extra) >= 0) {
    throw std::invalid_argument("ArmFrames: the trace has a column \"" + extra +
                                "\" but the model has only " + std::to_string(n) + " arm joints");
  }
  c.qw = requiredColumn(trace, "base_qw");
  c.qx = requiredColumn(trace, "base_qx");
  c.qy = requiredColumn(trace, "base_qy");
  c.qz = requiredColumn(trace, "base_qz");
  // The controller's torque when the trace has it, as Fig. 11 and the metrics show it; the
  // applied torque (the prescribed one in open loop) otherwise.
  c.tau = jointColumns(trace, "u", n, false);
  c.torque_symbol = "u";
  if (c.tau.empty()) {
    c.tau = jointColumns(trace, "tau", n, false);
    c.torque_symbol = "τ";
  }
  if (opt.show_desired) c.qd = jointColumns(trace, "qd", n, false);
  return c;
}

void ArmFrames::Impl::readRows(const sim::Trace& trace, const TraceColumns& c) {
  const std::vector<std::string>& names = trace.columns();
  auto col = [&](int i) -> const std::vector<double>& { return trace.column(names[i]); };
  auto vec = [&](const std::vector<int>& idx, std::size_t r, const char* what) {
    Eigen::VectorXd v(n);
    for (int k = 0; k < n; ++k) {
      v(k) = col(idx[k])[r];
      if (!std::isfinite(v(k))) {
        throw std::invalid_argument("ArmFrames: " + names[idx[k]] + " is not finite in row " +
                                    std::to_string(r) + " (" + what + ")");
      }
    }
    return v;
  };
  const std::size_t rows = trace.rowCount();
  for (std::size_t r = 0; r < rows; ++r) {
    const double tr = col(c.t)[r];
    if (!std::isfinite(tr) || (r > 0 && tr < t.back())) {
      throw std::invalid_argument("ArmFrames: t must be finite and non-decreasing (row " +
                                  std::to_string(r) + ")");
    }
    t.push_back(tr);
    q.push_back(vec(c.q, r, "joint angle"));
    if (!c.qd.empty()) qd.push_back(vec(c.qd, r, "desired joint angle"));
    if (!c.tau.empty()) {
      torqueSymbol = c.torque_symbol;
      Eigen::VectorXd v(n);
      for (int k = 0; k < n; ++k) v(k) = col(c.tau[k])[r];  // shown as printed, nan included
      tau.push_back(v);
    }
    Eigen::Quaterniond a(col(c.qw)[r], col(c.qx)[r], col(c.qy)[r], col(c.qz)[r]);
    const double norm = a.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1) > 1e-3) {
      throw std::invalid_argument("ArmFrames: the base attitude (base_qw..base_qz) in row " +
                                  std::to_string(r) + " is not a unit quaternion");
    }
    attitude.push_back(a.normalized());
  }
}

void ArmFrames::Impl::makeSystems(const model::ManipulatorParameters& params) {
  using graphics::raster::Hinting;
  font = opt.font_path.empty()
             ? std::make_unique<graphics::raster::Font>(Hinting::Slight)
             : std::make_unique<graphics::raster::Font>(opt.font_path, Hinting::Slight);
  auto drive = std::make_shared<NoTorque>();
  ff = std::make_unique<plant::Plant>(plant::PlantKind::FreeFloating, params, drive);
  dem = std::make_unique<plant::Plant>(plant::PlantKind::Dem, params, drive);
  ffState = ff->system().getDefaultState();
  demState = dem->system().getDefaultState();
}

void ArmFrames::Impl::frameTheRun() {
  // A row whose angles (joints, desired joints, base attitude) all lie within kSkip of the last
  // row framed is skipped: no point of it is more than ~1.5 cm (kSkip times the reach, per
  // angle) from where that row put it, well inside the framing's margin; runs that settle then
  // cost a few poses, not thousands.
  constexpr double kSkip = 2e-3;  // rad
  // In world axes (for the grid and the marker) and in the camera's (for the framing: an
  // oblique view fits the motion itself, not the corners of its world box).
  graphics::render::Bounds solids, in_view;
  const Eigen::Matrix3d basis = graphics::render::viewBasis(framing);
  std::size_t last = 0;
  const std::size_t rows = t.size();
  for (std::size_t r = 0; r < rows; ++r) {
    if (r > 0 && r + 1 < rows) {
      double d = (q[r] - q[last]).cwiseAbs().maxCoeff();
      if (desired()) d = std::max(d, (qd[r] - qd[last]).cwiseAbs().maxCoeff());
      d = std::max(d, attitude[r].angularDistance(attitude[last]));
      if (d < kSkip) continue;
    }
    last = r;
    for (const Scene& s : scenes(r, false)) {
      solids.extend(graphics::render::boundsOf(s));
      in_view.extend(graphics::render::boundsOf(s, basis));
    }
  }
  const double span = std::max(solids.size().maxCoeff(), 1e-3);
  // The grid on the far side of the motion, seen from the camera, the marker on the near side:
  // over every solid in an orthographic view (where that does not move its pixels), at C0 itself
  // in perspective.
  const int n = gridAxis;
  const bool fromBelow = framing.viewDirection[n] > 0;  // the camera looks towards +axis
  gridOffset = fromBelow ? solids.max[n] + 0.02 * span : solids.min[n] - 0.02 * span;
  const bool ortho = framing.projection == graphics::render::Projection::Orthographic;
  markerOffset =
      !ortho ? 0.0 : (fromBelow ? solids.min[n] - 0.05 * span : solids.max[n] + 0.05 * span);
  motion = solids;
  Scene marker;
  addComMarker(marker, n, markerOffset);
  if (opt.show_com) {
    motion.extend(graphics::render::boundsOf(marker));
    in_view.extend(graphics::render::boundsOf(marker, basis));
  }
  camera = graphics::render::frameViewBounds(in_view, static_cast<double>(opt.width) / opt.height,
                                             framing);
  graphics::render::Framing tileFraming = framing;
  tileFraming.margin = 0.09;  // a few pixels more than the frame's 6 % on small tiles
  tileCamera = graphics::render::frameViewBounds(
      in_view, static_cast<double>(opt.tile_width) / opt.tile_height, tileFraming);
  // The grid step of the frame's view, kept for the tiles too.
  Scene probe = scenes(0, false).front();
  probe.grid.normal = n;
  probe.grid.offset = gridOffset;
  gridStep = graphics::render::gridSpacing(probe, camera, opt.width, opt.height);
}

void ArmFrames::Impl::chooseView(const model::ManipulatorParameters& params) {
  planar = planarMotion(params, attitude);
  framing = frameViewFraming(opt.view, planar);
  const graphics::render::Framing top = graphics::render::topView();
  planView = framing.projection == top.projection && framing.viewDirection == top.viewDirection &&
             framing.up == top.up;
  gridAxis = mainAxis(framing.viewDirection);
  // The light of the plan view, (-0.35, 0.45, 1) in its camera basis (right, up, towards the
  // eye), turned with the camera.
  const Eigen::Vector3d f = framing.viewDirection.normalized();
  Eigen::Vector3d r = f.cross(framing.up);
  if (r.norm() < 1e-12) r = f.unitOrthogonal();
  r.normalize();
  const Eigen::Vector3d u = r.cross(f);
  toLight = (-0.35 * r + 0.45 * u - 1.0 * f).normalized();
  if (framing.projection == graphics::render::Projection::Orthographic)
    lift = -f * ghostLift(params);
}

ArmFrames::ArmFrames(const model::ManipulatorParameters& params, const sim::Trace& trace,
                     const ArmFrameOptions& options, graphics::render::RendererCache* renderers)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = options;
  if (!renderers) {
    m.ownRenderers = std::make_unique<graphics::render::RendererCache>();
    renderers = m.ownRenderers.get();
  }
  m.renderers = renderers;
  checkOptions(m.opt);
  m.n = armJoints(params);
  m.readRows(trace, m.findColumns(trace));
  m.chooseView(params);
  m.makeSystems(params);
  m.jointsPerLine = m.captionJointsPerLine();
  // One framing for the whole run: every row of both systems (and their desired poses).
  m.frameTheRun();
}

ArmFrames::~ArmFrames() = default;

const ArmFrameOptions& ArmFrames::options() const {
  return impl_->opt;
}
std::size_t ArmFrames::rowCount() const {
  return impl_->t.size();
}
bool ArmFrames::hasDesired() const {
  return impl_->desired();
}
const graphics::render::Camera& ArmFrames::camera() const {
  return impl_->camera;
}
bool ArmFrames::planar() const {
  return impl_->planar;
}

Eigen::Vector2d ArmFrames::toFramePixel(const Eigen::Vector3d& world, int view) const {
  const auto vps = impl_->frameViewports();
  if (view < 0 || view >= static_cast<int>(vps.size())) {
    throw std::out_of_range("ArmFrames: the frame has " + std::to_string(vps.size()) + " view(s)");
  }
  const graphics::render::Viewport& vp = vps[view];
  return impl_->camera.toPixel(world, vp.width, vp.height) + Eigen::Vector2d(vp.x, vp.y);
}

graphics::raster::Image ArmFrames::frame(std::size_t row) const {
  return impl_->render(row);
}

std::size_t ArmFrames::middleRow() const {
  const auto& t = impl_->t;
  return graphics::render::nearestSamples(t, {(t.front() + t.back()) / 2}).front();
}

graphics::raster::Image ArmFrames::filmstrip(int count) const {
  if (count < 1) throw std::invalid_argument("ArmFrames::filmstrip: count must be at least 1");
  std::vector<Image> tiles;
  std::vector<std::string> labels;
  for (std::size_t r : impl_->rowsAt(count)) {
    tiles.push_back(impl_->tile(r));
    labels.push_back(graphics::render::timeLabel(impl_->t[r]));
  }
  return graphics::render::makeFilmstrip(tiles, labels, *impl_->font);
}

graphics::raster::Image ArmFrames::filmstrip(const std::vector<FilmstripInstant>& instants) const {
  if (instants.empty()) throw std::invalid_argument("ArmFrames::filmstrip: no instants");
  std::vector<double> times;
  for (const auto& i : instants) times.push_back(i.t);
  const std::vector<std::size_t> rows = graphics::render::nearestSamples(impl_->t, times);
  std::vector<Image> tiles;
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    tiles.push_back(impl_->tile(rows[k]));
    labels.push_back(filmstripLabel({impl_->t[rows[k]], instants[k].what}));
  }
  return graphics::render::makeFilmstrip(tiles, labels, *impl_->font);
}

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

ArmFrameFiles ArmFrames::writeAll(const std::filesystem::path& out_dir, const std::string& stem,
                                  const ArmFrames* animated,
                                  const std::vector<FilmstripInstant>* instants,
                                  bool with_animation) const {
  if (stem.empty() || stem.find('/') != std::string::npos) {
    throw std::invalid_argument("ArmFrames::writeAll: the stem must be a non-empty file name");
  }
  std::filesystem::create_directories(out_dir);
  ArmFrameFiles f{stem + "-frame.png", stem + "-filmstrip.png", stem + "-animation.webp"};
  base::writeFileAtomic(out_dir / f.frame, graphics::raster::encodePng(frame(middleRow())));
  base::writeFileAtomic(out_dir / f.filmstrip, graphics::raster::encodePng(
                                                   instants ? filmstrip(*instants) : filmstrip(6)));
  if (!with_animation) {
    f.animation.clear();
    return f;
  }
  const ArmFrames& a = animated ? *animated : *this;
  const std::vector<std::uint8_t> webp =
      a.animation(a.options().animation_frames, a.options().animation_fps);
  base::writeFileAtomic(out_dir / f.animation,
                        std::string_view(reinterpret_cast<const char*>(webp.data()), webp.size()));
  return f;
}

}  // namespace spacearm::report
