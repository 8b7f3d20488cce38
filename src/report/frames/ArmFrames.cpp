// ArmFrames from a trace: its columns and rows read and checked, the two plants built to be posed.
#include "report/frames/ArmFrames.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "plant/NoTorque.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

namespace {

// The most joints whose frame captions name them (a 7-joint arm's names fill three lines).
constexpr int kNamedCaptionJoints = 7;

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
  // Each title band: the title's line with half its size above it (where it is drawn) and a
  // quarter below.
  auto band = [&](double size) {
    const graphics::raster::TextMetrics m = graphics::raster::measureText(*font, "Hg", size);
    return static_cast<int>(std::ceil(0.75 * size + m.ascent + m.descent));
  };
  viewBand = opt.titles ? band(kTitleSize) : 0;
  tileBand = opt.titles && sideBySide() ? band(kTileTitleSize) : 0;
  if (opt.height < 3 * viewBand) viewBand = 0;  // too small for a band: the view keeps it all
  if (opt.tile_height < 3 * tileBand) tileBand = 0;
  // The plants are only posed, never integrated: no torque.
  auto drive = std::make_shared<plant::NoTorque>();
  ff = std::make_unique<plant::Plant>(plant::PlantKind::FreeFloating, params, drive);
  dem = std::make_unique<plant::Plant>(plant::PlantKind::Dem, params, drive);
  ffDrawing = std::make_unique<ArmDrawing>(plant::PlantKind::FreeFloating, params);
  demDrawing = std::make_unique<ArmDrawing>(plant::PlantKind::Dem, params);
  // A mesh that cannot be read is said once, where the frames are drawn.
  for (const std::string& w : ffDrawing->warnings())
    std::cerr << "spacearm: warning: " << w << "\n";
  ffState = ff->system().getDefaultState();
  demState = dem->system().getDefaultState();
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
  // Names fit the caption's lines up to kNamedCaptionJoints joints; beyond, the numbers keep
  // the caption a few lines high (the case page's tables give the names).
  if (m.n <= kNamedCaptionJoints)
    for (int k = 0; k < m.n; ++k) m.jointNames.push_back(model::jointName(params, k));
  m.readRows(trace, m.findColumns(trace));
  m.chooseView(params);
  m.makeSystems(params);
  m.jointsPerLine = m.captionJointsPerLine();
  m.readTask(trace);
  // One framing for the whole run: every row of both systems (and their desired poses).
  m.frameTheRun();
  m.dashTheTask();
  m.legendLine = m.legendNeedsALine();
  if (m.opt.titles) m.ownLegend = m.legendRows();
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

std::vector<Eigen::Vector3d> ArmFrames::bodyOrigins(std::size_t row) const {
  const Impl& m = *impl_;
  if (row >= m.t.size()) throw std::out_of_range("ArmFrames: no row " + std::to_string(row));
  m.ff->setPose(m.ffState, m.q[row], m.attitude[row]);
  const SimTK::SimbodyMatterSubsystem& matter = m.ff->matter();
  std::vector<Eigen::Vector3d> out;
  for (int b = 1; b < matter.getNumBodies(); ++b) {
    const SimTK::Vec3 p =
        matter.getMobilizedBody(SimTK::MobilizedBodyIndex(b)).getBodyOriginLocation(m.ffState);
    out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

}  // namespace spacearm::report
