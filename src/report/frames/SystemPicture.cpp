// The picture of a system: one ArmFrames view of a one-row trace, widened by two label columns
// drawn with Cairo.
#include "report/frames/SystemPicture.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "graphics/raster/CairoImage.h"
#include "graphics/raster/Font.h"
#include "graphics/raster/Text.h"
#include "graphics/render/Scene.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "report/frames/ArmFrames.h"
#include "sim/Trace.h"

namespace spacearm::report {

namespace {

using graphics::raster::Image;
using graphics::raster::Rgba8;

constexpr Rgba8 kLabelText{52, 54, 60, 255};
constexpr Rgba8 kLeader{98, 101, 110, 255};

// The pose as the one row of a trace ArmFrames reads.
sim::Trace poseTrace(const Eigen::VectorXd& q, const Eigen::Quaterniond& a) {
  std::vector<std::string> columns = {"t", "base_qw", "base_qx", "base_qy", "base_qz"};
  std::vector<double> row = {0, a.w(), a.x(), a.y(), a.z()};
  for (int k = 0; k < q.size(); ++k) {
    columns.push_back("q" + model::jointLabel(k));
    row.push_back(q[k]);
  }
  sim::Trace t(columns);
  t.appendRow(row);
  return t;
}

ArmFrameOptions pictureFrameOptions(const SystemPictureOptions& o) {
  ArmFrameOptions f;
  f.width = o.width;
  f.height = o.height;
  f.samples = 1;
  f.supersample = 2;
  f.side_by_side = false;
  f.show_dem = false;
  f.show_desired = false;
  f.show_com = false;
  f.caption = false;
  f.titles = false;
  f.view = o.view;
  f.font_path = o.font_path;
  return f;
}

// Baselines for labels wanted at `want` (sorted), at least `step` apart, within [lo, hi]: each
// as near its own as the others let it be.
std::vector<double> spreadOut(const std::vector<double>& want, double step, double lo, double hi) {
  std::vector<double> y = want;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::max(y[i], i == 0 ? lo : y[i - 1] + step);
  for (std::size_t i = y.size(); i-- > 0;)
    y[i] = std::min(y[i], i + 1 == y.size() ? hi : y[i + 1] - step);
  for (std::size_t i = 0; i < y.size(); ++i)  // too many for the height: from the top down
    y[i] = std::max(y[i], i == 0 ? lo : y[i - 1] + step);
  return y;
}

void drawLabels(Image& img, const std::vector<PictureLabel>& labels,
                const graphics::raster::Font& font, double size) {
  cairo_surface_t* surface = graphics::raster::toCairoSurface(img);
  cairo_t* cr = cairo_create(surface);
  const graphics::raster::Text text(cr);
  const graphics::raster::TextStyle style{&font, size, graphics::raster::UnitRgba::of(kLabelText)};
  const graphics::raster::UnitRgba line = graphics::raster::UnitRgba::of(kLeader);
  const double middle = 0.5 * (text.ascent(style) - text.descent(style));
  for (const PictureLabel& l : labels) {
    const double end = l.on_left ? l.x + l.width + 0.3 * size : l.x - 0.3 * size;
    cairo_set_source_rgba(cr, line.r, line.g, line.b, line.a);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, end, l.baseline - middle);
    cairo_line_to(cr, l.anchor.x(), l.anchor.y());
    cairo_stroke(cr);
    cairo_arc(cr, l.anchor.x(), l.anchor.y(), 2.5, 0, 2 * M_PI);
    cairo_fill(cr);
    text.draw(l.text, l.x, l.baseline, style, graphics::raster::HAlign::Left,
              graphics::raster::VAlign::Baseline);
  }
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  img = graphics::raster::fromCairoSurface(surface);
  cairo_surface_destroy(surface);
}

// The view names the bodies too: each label's text and its body's centre of mass (world), which
// the view projects with its own camera as it turns (docs/replay.md).
nlohmann::json viewLabels(const std::vector<PictureLabel>& labels,
                          const std::vector<Eigen::Vector3d>& origins) {
  nlohmann::json out = nlohmann::json::array();
  for (const PictureLabel& l : labels) {
    const Eigen::Vector3d& at = origins[static_cast<std::size_t>(l.body)];
    out.push_back({l.text, {at.x(), at.y(), at.z()}});
  }
  return out;
}

}  // namespace

SystemPicture drawSystemPicture(const model::ManipulatorParameters& params,
                                const Eigen::VectorXd& q, const Eigen::Quaterniond& attitude,
                                const SystemPictureOptions& options,
                                graphics::render::RendererCache* renderers) {
  if (q.size() != params.armLinkCount())
    throw std::invalid_argument("drawSystemPicture: " + std::to_string(q.size()) +
                                " joint angles for " + std::to_string(params.armLinkCount()) +
                                " joints");
  const sim::Trace pose = poseTrace(q, attitude);
  const ArmFrames frames(params, pose, pictureFrameOptions(options), renderers);
  const Image view = frames.frame(0);
  const auto font =
      options.font_path.empty()
          ? std::make_unique<graphics::raster::Font>(graphics::raster::Hinting::Slight)
          : std::make_unique<graphics::raster::Font>(options.font_path,
                                                     graphics::raster::Hinting::Slight);
  const double size = options.label_size, pad = std::round(0.8 * size);
  const std::vector<Eigen::Vector3d> origins = frames.bodyOrigins(0);
  SystemPicture out;
  out.view_width = view.width();
  out.view_height = view.height();
  if (options.with_view) out.view = frames.replay(pose, 1);
  // Each body's label and which column it goes to.
  std::vector<PictureLabel> left, right;
  double left_width = 0, right_width = 0;
  for (std::size_t i = 0; i < origins.size(); ++i) {
    PictureLabel l;
    l.body = static_cast<int>(i);
    l.text = model::bodyTitle(params, static_cast<int>(i));
    l.width = graphics::raster::measureText(*font, l.text, size).width;
    l.anchor = frames.toFramePixel(origins[i], 0);
    if (l.anchor.x() < 0.5 * view.width()) {
      left_width = std::max(left_width, l.width);
      left.push_back(l);
    } else {
      right_width = std::max(right_width, l.width);
      right.push_back(l);
    }
  }
  const int left_column = left.empty() ? 0 : static_cast<int>(std::ceil(left_width + 3 * pad));
  const int right_column = right.empty() ? 0 : static_cast<int>(std::ceil(right_width + 3 * pad));
  out.view_x = left_column;
  // The columns in the view's own background (cleared as GL clears it), the picture one piece.
  const graphics::render::Color bg = graphics::render::Scene().background;
  auto byte = [](float c) { return static_cast<std::uint8_t>(std::lround(255.0f * c)); };
  out.image = Image(left_column + view.width() + right_column, view.height(),
                    Rgba8{byte(bg.x()), byte(bg.y()), byte(bg.z()), 255});
  graphics::raster::blit(out.image, view, left_column, 0);
  const graphics::raster::TextMetrics m = graphics::raster::measureText(*font, "Hg", size);
  const double step = std::ceil(1.5 * (m.ascent + m.descent));
  auto place = [&](std::vector<PictureLabel>& column, bool on_left) {
    std::sort(column.begin(), column.end(), [](const PictureLabel& a, const PictureLabel& b) {
      return a.anchor.y() < b.anchor.y();
    });
    std::vector<double> want;
    for (PictureLabel& l : column) {
      l.anchor.x() += left_column;
      want.push_back(l.anchor.y() + 0.5 * (m.ascent - m.descent));
    }
    const std::vector<double> y =
        spreadOut(want, step, pad + m.ascent, view.height() - pad - m.descent);
    for (std::size_t i = 0; i < column.size(); ++i) {
      column[i].baseline = std::round(y[i]);
      column[i].on_left = on_left;
      column[i].x = on_left ? pad : left_column + view.width() + 2 * pad;
      out.labels.push_back(column[i]);
    }
  };
  place(left, true);
  place(right, false);
  std::sort(out.labels.begin(), out.labels.end(),
            [](const PictureLabel& a, const PictureLabel& b) { return a.body < b.body; });
  drawLabels(out.image, out.labels, *font, size);
  if (options.with_view) out.view["labels"] = viewLabels(out.labels, origins);
  return out;
}

}  // namespace spacearm::report
