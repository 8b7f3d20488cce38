// Lays out the report folder and fills it, part by part, in a fixed order (byte-identical output).
#include "report/ReportBuilder.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <thread>
#include <variant>

#include "model/DemParameters.h"
#include "report/MetricsJson.h"
#include "report/ParallelFor.h"
#include "report/ScenarioSection.h"
#include "report/audit/Claims.h"
#include "report/audit/Provenance.h"
#include "report/audit/Readings.h"
#include "report/audit/Sha256.h"
#include "report/figures/FigureSlots.h"
#include "report/figures/FuzzyFigures.h"
#include "report/figures/ModelFigures.h"
#include "report/figures/RunFigureChoice.h"
#include "report/figures/RunFigures.h"
#include "report/files/AtomicFile.h"
#include "report/frames/ArmFrames.h"
#include "report/pages/FigureContext.h"
#include "report/pages/Pages.h"
#include "report/plot/Fonts.h"
#include "report/plot/Output.h"
#include "report/plot/TextFormat.h"
#include "report/render/Filmstrip.h"
#include "report/render/RendererCache.h"
#include "scenario/CaseName.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::report {

namespace fs = std::filesystem;

namespace {

// The controller whose run gets the arm frames when it is listed: the paper's own.
const char* kPaperController = "fsmpid";
const char* kOpenLoop = "open-loop";

// The metrics' keys of the active joints, joint 2 first ("2", "3", ..., numbered as the paper).
std::vector<std::string> jointKeys(std::size_t joints) {
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < joints; ++k) keys.push_back(std::to_string(k + 2));
  return keys;
}

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}
std::string sci(double x) {
  if (!std::isfinite(x)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}
double number(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : NAN;
}

// A plot figure's context on the page in page_dir (its PNG at 2x, its SVG and PDF beside it).
nlohmann::json figureJson(const fs::path& page_dir, const std::string& src, const std::string& alt,
                          const std::string& caption) {
  return figureContext(page_dir, src, alt, caption, kFigureDensity);
}

nlohmann::json saveFigureJson(const plot::Figure& fig, const plot::Fonts& fonts,
                              const fs::path& dir, const std::string& rel_dir,
                              const std::string& stem, const std::string& caption) {
  plot::saveFigure(fig, fonts, dir / rel_dir / stem, kFigureDensity);
  return figureJson(dir, rel_dir + "/" + stem + ".png", fig.title, caption);
}

double maxAbsDifference(const sim::Trace& a, const sim::Trace& b,
                        const std::vector<std::string>& columns) {
  double d = 0;
  for (const auto& c : columns)
    for (std::size_t i = 0; i < std::min(a.rowCount(), b.rowCount()); ++i)
      d = std::max(d, std::abs(a.column(c)[i] - b.column(c)[i]));
  return d;
}

bool sameSystem(const model::ManipulatorParameters& a, const model::ManipulatorParameters& b) {
  if (a.bodies.size() != b.bodies.size() || a.joint_axes != b.joint_axes) return false;
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const auto &x = a.bodies[i], &y = b.bodies[i];
    if (x.mass != y.mass || x.inertia != y.inertia || x.L != y.L || x.R != y.R) return false;
  }
  return true;
}

// Every system of the cases other than the paper's, in order of first use, each with its bodies
// and its DEM by Eq. (11), named by the cases that simulate it.
nlohmann::json otherSystems(const ReportInput& in) {
  const model::ManipulatorParameters paper = model::table4();
  std::vector<std::pair<const model::ManipulatorParameters*, std::vector<std::string>>> systems;
  for (const ReportCase& rc : in.cases) {
    const model::ManipulatorParameters& p = rc.scenario.system;
    if (sameSystem(p, paper)) continue;
    auto it = std::find_if(systems.begin(), systems.end(),
                           [&](const auto& s) { return sameSystem(*s.first, p); });
    if (it == systems.end())
      systems.push_back({&p, {rc.scenario.name}});
    else
      it->second.push_back(rc.scenario.name);
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [p, cases] : systems) {
    std::string names;
    for (std::size_t i = 0; i < cases.size(); ++i)
      names += (i == 0 ? "" : i + 1 == cases.size() ? " and " : ", ") + cases[i];
    const std::string joints =
        std::to_string(p->armLinkCount()) + " active joint" + (p->armLinkCount() == 1 ? "" : "s");
    out.push_back({{"name", "The system of " + names + " (" + joints + ")"},
                   {"tables", nlohmann::json::array({bodiesTable("Bodies", *p),
                                                     demTable("DEM, computed by Eq. (11)", *p)})}});
  }
  return out;
}

// The model section: Table 4, Table 5 beside the printed one, and the measured figures.
nlohmann::json modelSection(const ReportInput& in, const plot::Fonts& fonts, const fs::path& dir,
                            nlohmann::json& summary_model) {
  const model::ManipulatorParameters p = model::table4();
  const model::DemParameters dem = model::mapToDem(p);
  nlohmann::json t4 = nlohmann::json::array(), t5 = nlohmann::json::array();
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const auto& b = p.bodies[i];
    t4.push_back({{"link", i == 0 ? std::string("base") : std::to_string(i + 1)},
                  {"L", i == 0 ? std::string("—") : fixed(b.L.x(), 3)},
                  {"R", fixed(b.R.x(), 3)},
                  {"m", fixed(b.mass, 3)},
                  {"I", fixed(b.inertia(2, 2), 3)}});
  }
  const auto printed = model::printedTable5();
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const auto& l = dem.links[i];
    t5.push_back({{"link", std::to_string(i + 1)},
                  {"W", fixed(l.W.x(), 6)},
                  {"lc", fixed(l.lc.x(), 6)},
                  {"m", fixed(l.mass, 6)},
                  {"I", fixed(l.inertia(2, 2), 6)},
                  {"W_printed", fixed(printed[i].W, 3)},
                  {"lc_printed", fixed(printed[i].lc, 3)},
                  {"m_printed", fixed(printed[i].m, 1)},
                  {"I_printed", fixed(printed[i].I, 1)}});
  }
  const ModelEvidence& m = in.model;
  const int n = p.armLinkCount();
  std::vector<std::string> q_cols, ee_cols{"ee_x", "ee_y", "ee_z"};
  for (int k = 0; k < n; ++k) q_cols.push_back("q" + std::to_string(k + 2));
  const double dq = maxAbsDifference(m.free_floating, m.dem, q_cols);
  const double dee = maxAbsDifference(m.free_floating, m.dem, ee_cols);
  double drift = 0, dL = 0, dT = 0;
  const sim::Trace& c = m.coast;
  for (std::size_t i = 0; i < c.rowCount(); ++i) {
    drift = std::max(drift,
                     std::hypot(c.column("com_x")[i], c.column("com_y")[i], c.column("com_z")[i]));
    dL = std::max(dL, std::hypot(c.column("L_x")[i] - c.column("L_x")[0],
                                 c.column("L_y")[i] - c.column("L_y")[0],
                                 c.column("L_z")[i] - c.column("L_z")[0]));
    dT = std::max(dT, std::abs(c.column("ke")[i] - c.column("ke")[0]));
  }
  const double L0 = std::hypot(c.column("L_x")[0], c.column("L_y")[0], c.column("L_z")[0]);
  const double T0 = c.column("ke")[0];
  summary_model = {{"equivalence_case", m.equivalence_case},
                   {"equivalence_max_dq", dq},
                   {"equivalence_max_dee", dee},
                   {"conservation_case", m.conservation_case},
                   {"com_drift_max", drift},
                   {"momentum_change_relative", dL / L0},
                   {"energy_change_relative", dT / T0}};

  nlohmann::json figures = nlohmann::json::array();
  figures.push_back(saveFigureJson(
      equivalenceFigure(m.free_floating, m.dem, m.equivalence_case), fonts, dir, "model",
      "equivalence",
      "Same torques, same initial state: the free-floating system and its DEM, each integrated "
      "by Simbody. Largest joint-angle difference " +
          sci(dq) + " rad, end effector " + sci(dee) + " m over 20 s."));
  figures.push_back(saveFigureJson(
      conservationFigure(c, m.conservation_case, true), fonts, dir, "model", "conservation",
      "Torque-free free-floating plant: C0 stays within " + sci(drift) +
          " m of the origin; angular momentum changes by " + sci(dL / L0) +
          " and kinetic energy by " + sci(dT / T0) + " (relative)."));
  nlohmann::json notes = {
      "Eq. (11) in the form of Liang, Xu and Bergerman (1998); exact values are used.",
      "m'_1 has no effect: link 1's centre of mass sits on the pivot C0."};
  nlohmann::json section = {{"table4", t4}, {"table5", t5}, {"figures", figures}, {"notes", notes}};
  // Left out when there is none (an empty list would leave a blank line in the page).
  nlohmann::json systems = otherSystems(in);
  if (!systems.empty()) section["systems"] = systems;
  return section;
}

nlohmann::json fuzzySection(const scenario::Scenario& sc, const plot::Fonts& fonts,
                            const fs::path& dir) {
  nlohmann::json figures = nlohmann::json::array();
  const std::pair<FuzzyOutput, const char*> outputs[] = {
      {FuzzyOutput::KPN, "kpn"}, {FuzzyOutput::KDN, "kdn"}, {FuzzyOutput::Alpha, "alpha"}};
  for (const auto& [which, stem] : outputs)
    figures.push_back(saveFigureJson(
        fuzzySurfaceFigure(sc.control.fuzzy, which), fonts, dir, "fuzzy", stem,
        "Product inference and centre-average defuzzification over the 49 rules, 7 Gaussian terms "
        "per input (sigma 0.3); white lines at the term centres."));
  return {{"figures", figures}};
}

std::vector<double> edgeTimes(const scenario::Scenario& sc) {
  std::vector<double> all;
  for (const auto& r : sc.references)
    for (const auto& e : r.edges()) all.push_back(e.time);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

nlohmann::json metricRows(const nlohmann::json& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& joint : jointKeys(m["joints"].size()))
    for (const auto& [key, v] : m["joints"][joint].items())
      rows.push_back({{"name", key + " (joint " + joint + ")"},
                      {"value", v.is_number() ? sci(v.get<double>()) : std::string("—")}});
  for (const auto& [key, v] : m.items()) {
    if (key == "joints" || key == "case" || key == "controller" || key == "ok") continue;
    rows.push_back(
        {{"name", key},
         {"value", v.is_number() ? sci(v.get<double>())
                                 : std::string(v.is_string() ? v.get<std::string>() : "—")}});
  }
  return rows;
}

// Frames of the paper's controller's run (or the first that finished): the free-floating system
// beside its DEM, the desired pose as a ghost. Null when no run finished.
nlohmann::json writeCaseFrames(const ReportCase& rc, const fs::path& case_dir,
                               render::RendererCache& renderers) {
  const scenario::ControllerRun* run = nullptr;
  for (const auto& r : rc.runs)
    if (r.result.ok && (!run || r.controller == kPaperController)) run = &r;
  if (!run) return nullptr;
  // Sized for a page column. The still frame and the filmstrip show the two systems side by side;
  // the animation overlays the DEM on the free-floating system in one view of the same size,
  // which halves its cost (36 frames of it are most of a case's rendering time).
  // Drawn 1:1 for the page's slots (figures/FigureSlots.h): the still frame's two views and
  // their gap, and the filmstrip's six tiles with its padding and gaps, fill a full slot; the
  // animation's one view a half slot. Their captions are then their size in px on the page.
  ArmFrameOptions still;
  still.width = (static_cast<int>(kFullSlot) - still.gap_px) / 2;
  still.height = still.width * 5 / 8;
  // The filmstrip: six tiles, each in a 1 px border, with its padding and gaps.
  const render::FilmstripStyle strip;
  still.tile_width = (static_cast<int>(kFullSlot) - 2 * strip.paddingPx - 5 * strip.gapPx) / 6 - 2;
  still.tile_height = still.tile_width * 5 / 8;
  still.view = {rc.scenario.report.view, rc.scenario.report.view_azimuth_deg,
                rc.scenario.report.view_elevation_deg};
  const ArmFrames frames(rc.scenario.system, run->result.trace, still, &renderers);
  ArmFrameOptions moving = still;
  moving.side_by_side = false;
  moving.width = static_cast<int>(kHalfSlot);
  moving.height = moving.width * 5 / 8;
  moving.animation_frames = 36;
  moving.animation_fps = 9;
  const ArmFrames overlay(rc.scenario.system, run->result.trace, moving, &renderers);
  const ArmFrameFiles files = frames.writeAll(case_dir / "frames", run->controller, &overlay);
  const std::string who = " (" + run->controller + ")";
  const std::string ghost = frames.hasDesired() ? ", the desired pose as a faint ghost" : "";
  return {{"frame", figureContext(case_dir, "frames/" + files.frame, "arm frame" + who,
                                  "Mid-run: the free-floating system (left) and its DEM (right)" +
                                      ghost + ", C0 marked" + who + ".",
                                  kFrameDensity)},
          {"filmstrip", figureContext(case_dir, "frames/" + files.filmstrip, "filmstrip" + who,
                                      "Six poses over the run" + who + ".", kFrameDensity)},
          {"animation",
           figureContext(case_dir, "frames/" + files.animation, "animation" + who,
                         "The whole run, animated (WebP): the DEM as a green ghost over the "
                         "free-floating system" +
                             who + ".",
                         kFrameDensity)}};
}

// The largest value of a joint metric over every joint of a run (NaN when none has it).
double maxOverJoints(const nlohmann::json& r, const char* key) {
  double m = NAN;
  for (const auto& [joint, jm] : r["joints"].items()) {
    const double v = jm.contains(key) ? number(jm[key]) : NAN;
    if (std::isfinite(v)) m = std::isfinite(m) ? std::max(m, v) : v;
  }
  return m;
}

// The comparison over every controller and case: a table of the main metrics and bar charts,
// per joint for every joint of any case (a case with fewer joints has no value there).
nlohmann::json comparisonSection(const nlohmann::json& runs, const plot::Fonts& fonts,
                                 const fs::path& dir) {
  std::vector<std::string> cases, controllers;
  std::size_t joint_count = 0;
  for (const auto& r : runs) {
    // Open-loop runs have no tracking metrics: nothing to compare.
    if (r["controller"] == kOpenLoop) continue;
    if (std::find(cases.begin(), cases.end(), r["case"]) == cases.end()) cases.push_back(r["case"]);
    if (std::find(controllers.begin(), controllers.end(), r["controller"]) == controllers.end())
      controllers.push_back(r["controller"]);
    joint_count = std::max(joint_count, r["joints"].size());
  }
  const std::vector<std::string> joints = jointKeys(joint_count);
  auto find = [&](const std::string& c, const std::string& k) -> const nlohmann::json* {
    for (const auto& r : runs)
      if (r["case"] == c && r["controller"] == k) return &r;
    return nullptr;
  };
  auto joint = [](const nlohmann::json& r, const std::string& j, const char* key) {
    return r["joints"].contains(j) ? number(r["joints"][j][key]) : NAN;
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : cases)
    for (const auto& k : controllers) {
      const nlohmann::json* r = find(c, k);
      if (!r) continue;
      nlohmann::json cells = {c, k};
      for (const auto& j : joints) cells.push_back(fixed(joint(*r, j, "iae"), 4));
      for (const auto& j : joints) cells.push_back(fixed(joint(*r, j, "overshoot_pct"), 1));
      cells.push_back(sci(maxOverJoints(*r, "steady_state_error")));
      cells.push_back(fixed(maxOverJoints(*r, "peak_torque"), 2));
      cells.push_back(fixed(number((*r)["effort"]), 2));
      cells.push_back(fixed(number((*r)["chattering"]), 2));
      cells.push_back(fixed(number((*r)["base_rotation_max"]), 3));
      cells.push_back(fixed(number((*r)["recovery_time_s"]), 2));
      rows.push_back({{"cells", cells}});
    }
  struct Bar {
    std::string stem, metric, symbol, unit;
    std::function<double(const nlohmann::json&)> value;
  };
  std::vector<Bar> bars;
  for (const auto& j : joints)
    bars.push_back({"iae" + j, "IAE of joint " + j, "IAE" + plot::subscript(std::stoi(j)), "rad s",
                    [&, j](const nlohmann::json& r) { return joint(r, j, "iae"); }});
  for (const auto& j : joints)
    bars.push_back({"overshoot" + j, "overshoot of joint " + j, "overshoot", "%",
                    [&, j](const nlohmann::json& r) { return joint(r, j, "overshoot_pct"); }});
  bars.push_back({"peak-torque", "peak torque", "max |\u03c4|", "N m",
                  [&](const nlohmann::json& r) { return maxOverJoints(r, "peak_torque"); }});
  bars.push_back({"effort", "control effort", "\u222b\u03c4\u1d40\u03c4 dt", "N\u00b2 m\u00b2 s",
                  [&](const nlohmann::json& r) { return number(r["effort"]); }});
  nlohmann::json figures = nlohmann::json::array();
  if (!cases.empty())
    for (const Bar& b : bars) {
      MetricTable t;
      t.metric = b.metric;
      t.symbol = b.symbol;
      t.unit = b.unit;
      t.cases = cases;
      t.controllers = controllers;
      for (const auto& k : controllers) {
        std::vector<double> v;
        for (const auto& c : cases) {
          const nlohmann::json* r = find(c, k);
          v.push_back(r ? b.value(*r) : NAN);
        }
        t.values.push_back(v);
      }
      figures.push_back(saveFigureJson(metricBarsFigure(t), fonts, dir, "comparison",
                                       "bars-" + b.stem,
                                       "The " + b.metric + " of every controller in every case."));
    }
  nlohmann::json headers = {"case", "controller"};
  for (const auto& j : joints) headers.push_back("IAE" + plot::subscript(std::stoi(j)));
  for (const auto& j : joints)
    headers.push_back("overshoot" + plot::subscript(std::stoi(j)) + " %");
  for (const char* h : {"steady-state error", "peak |\u03c4|", "effort", "chattering",
                        "base rotation", "recovery (s)"})
    headers.push_back(h);
  return {{"headers", headers}, {"rows", rows}, {"figures", figures}};
}

// What one case contributes to the index and the summary.
struct CaseOutput {
  nlohmann::json scenario, index;
  std::vector<nlohmann::json> runs;
};

// Whether a run gets the per-run figures: every listed controller, or those of figures_for.
bool getsFigures(const scenario::Scenario& sc, const std::string& controller) {
  const auto& only = sc.report.figures_for;
  return !only || std::find(only->begin(), only->end(), controller) != only->end();
}

bool torqueFree(const scenario::Scenario& sc) {
  return std::all_of(sc.torques.begin(), sc.torques.end(), [](const sim::TorqueProfile& p) {
    return p.constant == 0 &&
           std::all_of(p.steps.begin(), p.steps.end(),
                       [](const auto& s) { return s.value == 0; }) &&
           std::all_of(p.sinusoids.begin(), p.sinusoids.end(),
                       [](const auto& s) { return s.amplitude == 0; });
  });
}

// The figures of an open-loop run beyond the paper's set: the joint angles and rates (one run of
// the comparison figure, titled as the run's own), and the momentum and energy.
void writeOpenLoopFigures(const scenario::Scenario& sc, const sim::Trace& trace,
                          const plot::Fonts& fonts, const fs::path& case_dir,
                          nlohmann::json& figures) {
  const std::vector<LabeledTrace> one = {{kOpenLoop, &trace}};
  auto alone = [&](const char* stem, const std::string& title, const std::string& caption) {
    plot::Figure f = comparisonFigure(one, stem, sc.name);
    f.title = title + " \u2014 " + sc.name + ", open loop";
    for (auto& panel : f.panels) panel.legend = plot::LegendPlacement::Hidden;
    figures.push_back(saveFigureJson(f, fonts, case_dir, kOpenLoop, stem, caption));
  };
  alone("q", "Joint angles", "Joint angle of each active joint under the prescribed torques.");
  alone("dq", "Joint rates", "Joint rate of each active joint under the prescribed torques.");
  const bool free = torqueFree(sc);
  figures.push_back(saveFigureJson(
      conservationFigure(trace, sc.name, free), fonts, case_dir, kOpenLoop, "momentum",
      free ? "No torque acts: C0 should stay put and the angular momentum and kinetic energy "
             "stay constant; their drifts show the integration error."
           : "C0 and the angular momentum about it: the joint torques are internal, so both "
             "should stay constant; their drifts show the integration error."));
  if (!free)
    alone("ke", "Kinetic energy", "Kinetic energy of the system: the joint torques do work on it.");
}

// Writes one case's folder: data, the per-run figures, comparisons, frames, the resolved
// scenario and its page.
CaseOutput writeCase(const ReportCase& rc, const std::string& folder, const fs::path& dir,
                     const plot::Fonts& fonts, render::RendererCache& renderers, const Pages& pages,
                     const Progress& progress) {
  CaseOutput out;
  const scenario::Scenario& sc = rc.scenario;
  const fs::path case_dir = dir / folder;
  out.scenario =
      nlohmann::json({{"name", sc.name}, {"source", sc.source}, {"sha256", sha256Hex(rc.toml)}});
  const std::vector<std::string> joints = jointKeys(sc.system.armLinkCount());
  nlohmann::json case_runs = nlohmann::json::array(), index_runs = nlohmann::json::array();
  std::vector<LabeledTrace> labeled;
  bool case_ok = true;
  for (const scenario::ControllerRun& run : rc.runs) {
    progress(sc.name + " / " + run.controller, "write");
    const bool open_loop = run.controller == kOpenLoop;
    const fs::path run_dir = case_dir / run.controller;
    fs::create_directories(run_dir);
    files::writeFileAtomic(run_dir / "trace.csv", run.result.trace.toCsv());
    nlohmann::json m =
        metricsJson(sc.name, run.controller, run.result.ok, run.result.failure, run.metrics);
    files::writeFileAtomic(run_dir / "metrics.json", metricsFile(m).dump(2) + "\n");
    out.runs.push_back(m);
    case_ok = case_ok && run.result.ok;
    if (run.result.ok && !open_loop) labeled.push_back({run.controller, &run.result.trace});

    nlohmann::json figures = nlohmann::json::array(), figure_notes = nlohmann::json::array();
    if (getsFigures(sc, run.controller) && run.result.ok) {
      progress(sc.name + " / " + run.controller, "plot");
      RunInfo info;
      info.case_name = sc.name;
      info.controller = run.controller;
      info.delta = sc.control.sliding_mode.delta;
      info.disturbance_onset = scenario::disturbanceOnset(sc);
      info.reference_edges = edgeTimes(sc);
      if (open_loop) writeOpenLoopFigures(sc, run.result.trace, fonts, case_dir, figures);
      for (RunFigure which : applicableRunFigures(run.controller, run.result.trace, info)) {
        plot::saveFigure(runFigure(which, run.result.trace, info), fonts,
                         run_dir / figureStem(which), kFigureDensity);
        const std::string caption = figureCaption(which, info);
        figures.push_back(figureJson(case_dir, run.controller + "/" + figureStem(which) + ".png",
                                     caption, caption));
      }
      for (const std::string& note : leftOutNotes(run.controller)) figure_notes.push_back(note);
    } else if (run.result.ok) {
      std::string listed;
      for (const auto& c : *sc.report.figures_for) listed += (listed.empty() ? "" : ", ") + c;
      figure_notes.push_back("No per-run figures for " + run.controller +
                             ": the scenario's [report] figures_for names " + listed +
                             " alone. The comparison figures below show every controller.");
    }
    nlohmann::json iae = nlohmann::json::array(), overshoot = nlohmann::json::array(),
                   sse = nlohmann::json::array();
    auto jv = [&](const std::string& j, const char* k) {
      return m["joints"].contains(j) && m["joints"][j].contains(k) ? number(m["joints"][j][k])
                                                                   : NAN;
    };
    for (const auto& j : joints) {
      iae.push_back(fixed(jv(j, "iae"), 4));
      overshoot.push_back(fixed(jv(j, "overshoot_pct"), 1));
      sse.push_back(sci(jv(j, "steady_state_error")));
    }
    index_runs.push_back({{"controller", run.controller},
                          {"ok", run.result.ok},
                          {"iae", iae},
                          {"overshoot", overshoot},
                          {"sse", sse},
                          {"peak_torque", fixed(maxOverJoints(m, "peak_torque"), 2)}});
    nlohmann::json case_run = {
        {"controller", run.controller},
        {"ok", run.result.ok},
        {"failure", run.result.ok ? nlohmann::json(nullptr) : nlohmann::json(run.result.failure)},
        {"trace_csv", run.controller + "/trace.csv"},
        {"metrics_json", run.controller + "/metrics.json"},
        {"figures", figures},
        {"metrics", metricRows(m)}};
    if (!figure_notes.empty()) case_run["figure_notes"] = figure_notes;
    if (open_loop)
      case_run["metrics_note"] =
          "The torques are prescribed: there is no reference, so no tracking metric (IAE, "
          "overshoot, effort and the others of docs/metrics.md measure a controller); "
          "metrics.json has them as null.";
    case_runs.push_back(case_run);
  }
  progress(sc.name, "compare");
  nlohmann::json comparison = nlohmann::json::array();
  if (!labeled.empty() && rc.runs.size() > 1)
    for (const WrittenFigure& w : writeComparisonFigures(
             labeled, sc.name, {"e", "tau", "S", "V", "base_yaw"}, {}, fonts, case_dir))
      comparison.push_back(figureJson(case_dir, w.png, w.caption, w.caption));
  progress(sc.name, "render");
  const nlohmann::json frames = writeCaseFrames(rc, case_dir, renderers);
  fs::create_directories(case_dir);
  files::writeFileAtomic(case_dir / "scenario.toml", scenario::resolvedScenarioToml(sc));
  nlohmann::json case_page = {
      {"title", sc.name + " \u2014 spacearm reproduction report"},
      {"index_page", "../index.html"},
      {"case", {{"name", sc.name}, {"description", sc.description}, {"source", sc.source}}},
      {"scenario", scenarioSection(sc, "scenario.toml")},
      {"comparison_figures", comparison},
      {"runs", case_runs}};
  if (rc.runs.size() <= 1)
    case_page["comparison_note"] = "One run: there is nothing to compare it with.";
  if (!frames.is_null()) case_page["frames"] = frames;
  files::writeFileAtomic(case_dir / "index.html", pages.renderCase(case_page));
  out.index = nlohmann::json({{"name", sc.name},
                              {"description", sc.description},
                              {"page", folder + "/index.html"},
                              {"ok", case_ok},
                              {"joints", joints},
                              {"runs", index_runs}});
  return out;
}

// What the claims audit reads of each finished run: the kind of its case, from the scenario.
std::vector<AuditedRun> auditedRuns(const ReportInput& in) {
  std::vector<AuditedRun> out;
  for (const ReportCase& rc : in.cases) {
    const scenario::Scenario& sc = rc.scenario;
    AuditedRun base;
    base.case_name = sc.name;
    base.exact_model = !sc.estimate.has_value();
    if (sc.estimate)
      for (std::size_t i = 0; i < sc.system.bodies.size(); ++i) {
        const auto &plant = sc.system.bodies[i], &model = sc.estimate->bodies[i];
        base.model_error =
            std::max({base.model_error, std::abs(model.mass / plant.mass - 1),
                      (model.inertia - plant.inertia).norm() / plant.inertia.norm()});
      }
    base.step_references = std::all_of(sc.references.begin(), sc.references.end(), [](auto& r) {
      return std::holds_alternative<control::StepReference>(r.shape());
    });
    for (const auto& joint : sc.disturbances) {
      double d = 0;
      for (const auto& step : joint) d += step.value;
      base.disturbance.push_back(d);
    }
    base.k1 = sc.control.sliding_mode.k1;
    base.k2 = sc.control.sliding_mode.k2;
    base.delta = sc.control.sliding_mode.delta;
    for (const scenario::ControllerRun& run : rc.runs) {
      if (!run.result.ok || !run.metrics) continue;
      AuditedRun r = base;
      r.controller = run.controller;
      r.metrics = *run.metrics;
      const sim::Trace& t = run.result.trace;
      for (std::size_t j = 0; j < r.metrics.joints.size(); ++j) {
        const std::string S = "S" + std::to_string(j + 2);
        if (t.indexOf(S) >= 0 && t.rowCount() > 0) r.final_S.push_back(t.column(S).back());
      }
      out.push_back(std::move(r));
    }
  }
  return out;
}

// The case folders: the case names, which the loader has checked to be safe folder names
// (CaseName.h) and the caller to be distinct; checked again here, before anything is written.
std::vector<std::string> caseFolders(const std::vector<ReportCase>& cases) {
  std::vector<std::string> folders;
  for (const ReportCase& rc : cases) {
    const std::string& folder = rc.scenario.name;
    if (const auto problem = scenario::caseNameProblem(folder))
      throw std::invalid_argument("writeReport: case name \"" + folder + "\" " + *problem);
    for (const auto& f : folders)
      if (scenario::caseNameKey(f) == scenario::caseNameKey(folder))
        throw std::invalid_argument("writeReport: two cases named \"" + folder + "\"");
    folders.push_back(folder);
  }
  return folders;
}

// What the parallel part of the report gives the index and the summary.
struct Sections {
  std::vector<CaseOutput> cases;  // in case order
  nlohmann::json model, summary_model, fuzzy;
};

// The model and fuzzy sections and every case, in parallel: each writes only its own files, and
// the results are gathered in case order, so the output does not depend on jobs. The model and
// fuzzy sections need no run: they are two more jobs of the same pool, first (the cases' jobs are
// longer, so the pool ends more evenly).
Sections writeSections(const ReportInput& in, const std::vector<std::string>& folders,
                       const fs::path& dir, const Pages& pages, const Progress& progress,
                       int jobs) {
  Sections out;
  out.cases.resize(in.cases.size());
  struct ThreadResources {
    const plot::Fonts fonts;          // FreeType faces are not shared between threads
    render::RendererCache renderers;  // nor are OSMesa contexts; reused from case to case
  };
  parallelFor(
      in.cases.size() + 2, jobs,
      [&] {
        // A thread out of work says so when its resources go.
        struct Resources : ThreadResources {
          const Progress* progress;
          explicit Resources(const Progress* p) : progress(p) {}
          ~Resources() { (*progress)("", "idle"); }
        };
        return std::make_unique<Resources>(&progress);
      },
      [&](std::size_t j, auto& thread) {
        if (j == 0) {
          progress("model", "plot");
          out.model = modelSection(in, thread->fonts, dir, out.summary_model);
        } else if (j == 1) {
          progress("fuzzy", "plot");
          static const scenario::Scenario kDefaults;  // no case: the default fuzzy constants
          out.fuzzy = fuzzySection(in.cases.empty() ? kDefaults : in.cases.front().scenario,
                                   thread->fonts, dir);
        } else {
          out.cases[j - 2] = writeCase(in.cases[j - 2], folders[j - 2], dir, thread->fonts,
                                       thread->renderers, pages, progress);
        }
      });
  return out;
}

// The claims audit on the runs and the model section's equivalence measures.
nlohmann::json claimsJson(const ReportInput& in, const nlohmann::json& summary_model) {
  ModelClaimsEvidence model_evidence;
  if (summary_model.contains("equivalence_max_dq")) {
    model_evidence.equivalence_max_dq = summary_model["equivalence_max_dq"].get<double>();
    model_evidence.equivalence_max_dee = summary_model["equivalence_max_dee"].get<double>();
  }
  nlohmann::json claims = nlohmann::json::array();
  for (const Claim& c : auditClaims(auditedRuns(in), model_evidence))
    claims.push_back({{"claim", c.claim},
                      {"evidence", c.evidence},
                      {"verdict", toString(c.verdict)},
                      {"verdict_class", badgeClass(c.verdict)}});
  return claims;
}

nlohmann::json readingsJson() {
  nlohmann::json readings = nlohmann::json::array();
  for (const Reading& r : readingsOfThePaper())
    readings.push_back({{"where", r.where}, {"reading", r.reading}, {"reason", r.reason}});
  return readings;
}

}  // namespace

nlohmann::json writeReport(const ReportInput& in, const fs::path& dir, const Progress& progress,
                           int jobs) {
  const plot::Fonts fonts;
  const Pages pages;
  const std::vector<std::string> folders = caseFolders(in.cases);
  Sections sections = writeSections(in, folders, dir, pages, progress, jobs);
  nlohmann::json runs = nlohmann::json::array();
  nlohmann::json scenarios = nlohmann::json::array();
  nlohmann::json cases_index = nlohmann::json::array();
  for (CaseOutput& o : sections.cases) {
    scenarios.push_back(o.scenario);
    cases_index.push_back(o.index);
    for (auto& r : o.runs) runs.push_back(r);
  }

  progress("comparison", "plot");
  const nlohmann::json comparison = comparisonSection(runs, fonts, dir);
  const nlohmann::json claims = claimsJson(in, sections.summary_model);

  nlohmann::json prov = provenance();
  prov["scenarios"] = scenarios;
  const nlohmann::json index = {
      {"title", "spacearm: a checked reproduction of Kharabian (2014)"},
      {"subtitle",
       "Fuzzy sliding-mode-PID control of a free-floating space manipulator through its "
       "dynamically equivalent manipulator"},
      {"claims", claims},
      {"model", sections.model},
      {"fuzzy", sections.fuzzy},
      {"cases", cases_index},
      {"comparison", comparison},
      {"readings", readingsJson()},
      {"provenance", prov}};
  progress("index", "write");
  files::writeFileAtomic(dir / "index.html", pages.renderIndex(index));

  nlohmann::json summary;
  summary["format_version"] = kFormatVersion;
  summary["program"] = provenance();
  summary["scenarios"] = scenarios;
  summary["claims"] = claims;
  summary["model"] = sections.summary_model;
  summary["runs"] = runs;
  files::writeFileAtomic(dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace spacearm::report
