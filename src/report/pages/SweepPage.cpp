// The sweep page's figures and context, from the rows of a sweep database.
#include "report/pages/SweepPage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "base/QuotedText.h"
#include "graphics/plot/Output.h"
#include "report/figures/FigureSlots.h"
#include "report/pages/FigureContext.h"
#include "report/pages/Pages.h"
#include "sim/Trace.h"
#include "study/SweepStatistics.h"

namespace spacearm::report {

namespace {

using nlohmann::json;

// How many of each controller's worst runs (by IAE) the page lists.
constexpr std::size_t kWorstRuns = 5;

const std::vector<graphics::plot::Color>& palette() {
  static const std::vector<graphics::plot::Color> colors = {
      graphics::plot::okabe_ito::blue,           graphics::plot::okabe_ito::vermillion,
      graphics::plot::okabe_ito::bluish_green,   graphics::plot::okabe_ito::orange,
      graphics::plot::okabe_ito::reddish_purple, graphics::plot::okabe_ito::sky_blue,
      graphics::plot::okabe_ito::black};
  return colors;
}

std::vector<std::string> controllersOf(const sweep::SweepData& data) {
  std::vector<std::string> out;
  const std::string& list = sweep::metaValue(data.meta, "controllers", "sweep");
  std::size_t start = 0;
  for (std::size_t i = 0; i <= list.size(); ++i)
    if (i == list.size() || list[i] == ',') {
      if (i > start) out.push_back(list.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

std::string label(const SweepMetric& m) {
  return m.name + (m.unit.empty() ? "" : " (" + m.unit + ")");
}

std::string shown(const std::optional<double>& x) {
  if (!x) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", *x);
  return buf;
}

// The width and height of PNG bytes, from their IHDR chunk (big-endian, at bytes 16 and 20).
PixelSize pngSize(const std::string& png) {
  auto word = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png.at(at + i));
    return static_cast<int>(v);
  };
  return {word(16), word(20)};
}

// "mass,inertia" as "mass, inertia".
std::string listed(std::string s) {
  for (std::size_t i = s.find(','); i != std::string::npos; i = s.find(',', i + 2))
    s.insert(i + 1, " ");
  return s;
}

}  // namespace

const std::vector<SweepMetric>& sweepPageMetrics() {
  static const std::vector<SweepMetric> metrics = {
      {"iae", "IAE", "rad s", "iae summed over the joints", true},
      {"overshoot_pct", "overshoot", "%", "overshoot_pct of the joint with the largest", false},
      {"peak_torque", "peak torque", "N m", "peak_torque of the joint with the largest", false},
      {"chattering", "chattering", "N m", "chattering", false},
      {"recovery_time_s", "recovery time", "s", "recovery_time_s", false},
      {"base_rotation_max", "largest base rotation", "rad", "base_rotation_max", false}};
  return metrics;
}

std::optional<double> sweepMetricValue(const sweep::SweepData& data, const sweep::RunRow& row,
                                       const SweepMetric& m) {
  if (!row.ok) return std::nullopt;
  std::optional<double> out;
  for (std::size_t i = 0; i < data.columns.metrics.size(); ++i) {
    const std::string& c = data.columns.metrics[i];
    // "iae" itself (a per-run metric) or "iae_2", "iae_3", ... (per joint).
    const bool joint = c.size() > m.key.size() + 1 && c.compare(0, m.key.size(), m.key) == 0 &&
                       c[m.key.size()] == '_' &&
                       c.find_first_not_of("0123456789", m.key.size() + 1) == std::string::npos;
    if (c != m.key && !joint) continue;
    const auto& v = row.metrics[i];
    if (!v) continue;
    out = !out ? *v : (m.sum_of_joints ? *out + *v : std::max(*out, *v));
  }
  return out;
}

std::vector<double> sweepValues(const sweep::SweepData& data, const std::string& controller,
                                const SweepMetric& m) {
  std::vector<double> out;
  for (const auto& r : data.rows)
    if (r.controller == controller)
      if (const auto v = sweepMetricValue(data, r, m); v && std::isfinite(*v)) out.push_back(*v);
  return out;
}

graphics::plot::Figure sweepMetricFigure(const sweep::SweepData& data, const SweepMetric& m) {
  const auto controllers = controllersOf(data);
  graphics::plot::Figure fig;
  fig.title = m.name;
  // A half slot: shown at its own size, two side by side (figures/FigureSlots.h).
  fig.width = kHalfSlot;
  graphics::plot::Panel box;
  box.title = "box plot";
  box.bars = graphics::plot::BarChart{controllers, {}};
  box.y.label = label(m);
  box.legend = graphics::plot::LegendPlacement::Hidden;
  box.height = 210;
  graphics::plot::Panel ecdf;
  ecdf.title = "empirical CDF (colours as above)";
  ecdf.x.label = label(m);
  ecdf.y.label = "share of runs";
  ecdf.y.min = 0;
  ecdf.y.max = 1;
  ecdf.height = 200;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    const std::vector<double> v = sweepValues(data, controllers[c], m);
    if (v.empty()) continue;
    const graphics::plot::Color color = palette()[c % palette().size()];
    const study::BoxStatistics b = study::boxStatistics(v);
    const double x = static_cast<double>(c), w = 0.28, cap = 0.14;
    auto line = [&](std::vector<double> xs, std::vector<double> ys, double width) {
      box.lines.push_back(
          {"", std::move(xs), std::move(ys), color, graphics::plot::Dash::Solid, width});
    };
    line({x - w, x + w, x + w, x - w, x - w}, {b.q1, b.q1, b.q3, b.q3, b.q1}, 1.5);
    line({x - w, x + w}, {b.median, b.median}, 2.5);
    line({x, x}, {b.q3, b.whisker_hi}, 1.2);
    line({x, x}, {b.q1, b.whisker_lo}, 1.2);
    line({x - cap, x + cap}, {b.whisker_hi, b.whisker_hi}, 1.2);
    line({x - cap, x + cap}, {b.whisker_lo, b.whisker_lo}, 1.2);
    if (!b.outliers.empty())
      box.points.push_back({"", std::vector<double>(b.outliers.size(), x), b.outliers, color,
                            graphics::plot::MarkerShape::Circle, 4.5});
    lo = std::min(lo, b.whisker_lo);
    hi = std::max(hi, b.whisker_hi);
    for (double o : b.outliers) lo = std::min(lo, o), hi = std::max(hi, o);
    graphics::plot::LineSeries s{controllers[c], {}, {}, color};
    study::ecdfSteps(v, s.x, s.y);
    ecdf.lines.push_back(std::move(s));
  }
  // The box plot's own range, not the bars' zero.
  if (lo <= hi) {
    const double pad = hi > lo ? 0.06 * (hi - lo) : std::max(std::abs(lo) * 0.05, 1e-12);
    box.y.min = lo - pad;
    box.y.max = hi + pad;
  }
  // The box plot above names the controllers in the same colours: the steps keep the width.
  ecdf.legend = graphics::plot::LegendPlacement::Hidden;
  fig.panels = {box, ecdf};
  return fig;
}

std::string rerunCommand(const sweep::SweepData& data, const std::string& controller, long k) {
  const std::string& source = sweep::metaValue(data.meta, "scenario_source", "sweep");
  const std::string embedded = "embedded:";
  const std::string scenario =
      source.rfind(embedded, 0) == 0 ? source.substr(embedded.size()) : source;
  // Every value is one shell word: the file's values are checked when read, and quoted anyway.
  auto word = [](const std::string& s) { return base::shellQuoted(s); };
  return "spacearm sweep " + word(scenario) + " --spread " +
         word(sweep::metaValue(data.meta, "spread", "sweep")) + " --seed " +
         word(sweep::metaValue(data.meta, "seed", "sweep")) + " --runs " +
         word(sweep::metaValue(data.meta, "runs", "sweep")) + " --only-run " +
         word(std::to_string(k)) + " --controller " + word(controller);
}

namespace {

// Each page metric's entry: its figure, written through `write`, or a note when no run has a
// value.
json metricEntries(
    const sweep::SweepData& data, const graphics::plot::Fonts& fonts,
    const std::function<void(const std::filesystem::path&, const std::string&)>& write) {
  const auto controllers = controllersOf(data);
  json metrics = json::array();
  for (const SweepMetric& m : sweepPageMetrics()) {
    json entry = {{"name", label(m)}, {"how", m.how}};
    bool any = false;
    for (const auto& c : controllers) any = any || !sweepValues(data, c, m).empty();
    if (!any) {
      entry["note"] = label(m) + ": no run has a value (" + m.how +
                      " does not apply to this scenario, or every run failed).";
    } else {
      const graphics::plot::Figure fig = sweepMetricFigure(data, m);
      const std::string png = graphics::plot::renderPng(fig, fonts, kFigureDensity);
      write(m.key + ".png", png);
      write(m.key + ".svg", graphics::plot::renderSvg(fig, fonts));
      write(m.key + ".pdf", graphics::plot::renderPdf(fig, fonts));
      // The image's CSS size, as figureContext gives the report's: its pixels over the density.
      const PixelSize px = pngSize(png);
      entry["plot"] = {{"src", m.key + ".png"},
                       {"alt", "box plots and ECDFs of " + label(m)},
                       {"caption", label(m) + " per run: " + m.how + "."},
                       {"width", std::lround(px.width / kFigureDensity)},
                       {"height", std::lround(px.height / kFigureDensity)},
                       {"density", kFigureDensity},
                       {"svg", m.key + ".svg"},
                       {"pdf", m.key + ".pdf"}};
    }
    metrics.push_back(entry);
  }
  return metrics;
}

// A controller's entry: its finished and failed counts and its worst runs by IAE; its failed
// runs are added to `failed`.
json controllerEntry(const sweep::SweepData& data, const std::string& c, json& failed) {
  const SweepMetric& iae = sweepPageMetrics().front();
  const SweepMetric& overshoot = sweepPageMetrics()[1];
  const SweepMetric& peak = sweepPageMetrics()[2];
  std::vector<const sweep::RunRow*> ok;
  long n_failed = 0;
  for (const auto& r : data.rows) {
    if (r.controller != c) continue;
    if (r.ok && sweepMetricValue(data, r, iae)) ok.push_back(&r);
    if (!r.ok) {
      ++n_failed;
      failed.push_back({{"controller", c},
                        {"run", r.run},
                        {"reason", r.reason},
                        {"command", rerunCommand(data, c, r.run)}});
    }
  }
  // Worst first; equal IAEs by run index, so that the order is the same every time.
  std::stable_sort(ok.begin(), ok.end(), [&](const sweep::RunRow* a, const sweep::RunRow* b) {
    return *sweepMetricValue(data, *a, iae) > *sweepMetricValue(data, *b, iae);
  });
  json worst = json::array();
  for (std::size_t i = 0; i < ok.size() && i < kWorstRuns; ++i)
    worst.push_back({{"run", ok[i]->run},
                     {"iae", shown(sweepMetricValue(data, *ok[i], iae))},
                     {"overshoot", shown(sweepMetricValue(data, *ok[i], overshoot))},
                     {"peak_torque", shown(sweepMetricValue(data, *ok[i], peak))},
                     {"command", rerunCommand(data, c, ok[i]->run)}});
  return {{"name", c},
          {"ok_runs", static_cast<long>(ok.size())},
          {"failed_runs", n_failed},
          {"worst", worst}};
}

}  // namespace

std::string writeSweepPage(
    const sweep::SweepData& data, const graphics::plot::Fonts& fonts,
    const std::function<void(const std::filesystem::path&, const std::string&)>& write,
    const SweepDataLink& link) {
  auto meta = [&](const std::string& key) { return sweep::metaValue(data.meta, key, "sweep"); };
  json ctx;
  ctx["title"] = "Sweep of " + meta("scenario_name");
  const std::string how = meta("distribution") == "normal"
                              ? "normal, sigma a third of the spread, truncated at 3 sigma"
                              : meta("distribution");
  ctx["summary"] = meta("runs") + " runs per controller; each plant's " +
                   listed(meta("parameters")) + " drawn (" + how + ") within \u00b1" +
                   meta("spread") + " of the controller's model; seed " + meta("seed") + ".";
  ctx["data_href"] = link.href;
  ctx["data_name"] = std::filesystem::path(link.href).filename().string();
  ctx["data_is_database"] = link.database;
  ctx["metrics"] = metricEntries(data, fonts, write);
  json per_controller = json::array();
  json failed = json::array();
  for (const auto& c : controllersOf(data))
    per_controller.push_back(controllerEntry(data, c, failed));
  ctx["controllers"] = per_controller;
  ctx["failed"] = failed;
  ctx["any_failed"] = !failed.empty();
  json provenance = json::array();
  for (const auto& [k, v] : data.meta)
    if (k != "shard") provenance.push_back({{"key", k}, {"value", v}});
  ctx["meta"] = provenance;
  return Pages().renderSweep(ctx);
}

}  // namespace spacearm::report
