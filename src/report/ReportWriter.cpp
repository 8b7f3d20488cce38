// Lays out the report folder and fills it, part by part, in a fixed order (byte-identical output).
#include "report/ReportWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <optional>
#include <variant>

#include "base/AtomicFile.h"
#include "base/Provenance.h"
#include "base/Sha256.h"
#include "graphics/plot/Fonts.h"
#include "graphics/plot/Output.h"
#include "graphics/plot/TextFormat.h"
#include "graphics/raster/Png.h"
#include "graphics/render/Filmstrip.h"
#include "graphics/render/RendererCache.h"
#include "model/DemParameters.h"
#include "model/JointNumbering.h"
#include "report/MetricsJson.h"
#include "report/audit/AuditedRuns.h"
#include "report/audit/Readings.h"
#include "report/figures/FigureSlots.h"
#include "report/figures/FuzzyFigures.h"
#include "report/figures/ModelFigures.h"
#include "report/figures/RunFigureChoice.h"
#include "report/figures/RunFigureRegistry.h"
#include "report/figures/RunFigures.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/CaseFrames.h"
#include "report/pages/FigureContext.h"
#include "report/pages/Pages.h"
#include "report/sections/ModelSection.h"
#include "report/sections/RobustnessSection.h"
#include "report/sections/ScenarioSection.h"
#include "report/sections/SectionParts.h"
#include "scenario/CaseName.h"
#include "scenario/ScenarioWriter.h"
#include "sim/ControlledDrive.h"
#include "sim/MetricCatalog.h"
#include "study/Claims.h"

namespace spacearm::report {

namespace fs = std::filesystem;

namespace {

// The metrics' keys of the active joints, joint 2 first ("2", "3", ..., numbered as the paper).
std::vector<std::string> jointKeys(std::size_t joints) {
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < joints; ++k) keys.push_back(model::jointLabel(k));
  return keys;
}

double number(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : NAN;
}

// What the pages say of a part the report was written without (ReportParts).
const char* kNoFigures =
    "This report was written without its figures (spacearm report --only did not name them): the "
    "pages show the tables alone; trace.csv and metrics.json are complete.";
const char* kNoFrames =
    "This report was written without the arm frames (spacearm report --only did not name them).";
const char* kNoAnimation =
    "This report was written without the animation (spacearm report --no-animation).";
const char* kNoModelSection =
    "This report was written without the model section (spacearm report --no-model-section): "
    "the open-loop runs that check the DEM's equivalence and the conservation laws were not "
    "made (nor those of the systems beyond the paper's), so the Section 2 equivalence claim is not "
    "audited.";

nlohmann::json fuzzySection(const scenario::Scenario& sc, const graphics::plot::Fonts& fonts,
                            const fs::path& dir, bool with_figures) {
  nlohmann::json figures = nlohmann::json::array();
  if (!with_figures)
    return {{"figures", figures}, {"notes", nlohmann::json::array({kNoFiguresHere})}};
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

// A metric's unit as a page writes it (the catalogue's "rad^2 s" as "rad² s").
std::string pageUnit(std::string unit) {
  for (std::size_t at; (at = unit.find("^2")) != std::string::npos;) unit.replace(at, 2, "\u00b2");
  return unit;
}

std::string metricCell(const nlohmann::json& v) {
  return v.is_number()   ? shortNumber(v.get<double>())
         : v.is_string() ? v.get<std::string>()
                         : std::string("—");
}

// A run's metrics as its page shows them, named and with their units (sim/MetricCatalog.h): the
// per-joint ones with a column per joint, then the run's own.
nlohmann::json metricTables(const nlohmann::json& m) {
  const std::vector<std::string> joints = jointKeys(m["joints"].size());
  nlohmann::json headers = nlohmann::json::array(), per_joint = nlohmann::json::array(),
                 per_run = nlohmann::json::array();
  for (const std::string& j : joints) headers.push_back("joint " + j);
  for (const sim::MetricEntry& e : sim::metricCatalog()) {
    if (e.per_joint) {
      nlohmann::json values = nlohmann::json::array();
      for (const std::string& j : joints)
        values.push_back(metricCell(m["joints"][j].value(e.key, nlohmann::json())));
      per_joint.push_back({{"name", e.name},
                           {"definition", e.definition},
                           {"unit", pageUnit(e.unit)},
                           {"values", values}});
    } else if (m.contains(e.key)) {
      per_run.push_back({{"name", e.name},
                         {"definition", e.definition},
                         {"unit", pageUnit(e.unit)},
                         {"value", metricCell(m[e.key])}});
    }
  }
  // A key the catalogue does not know yet is shown under its own name rather than left out.
  for (const auto& [key, v] : m.items())
    if (key != "joints" && key != "case" && key != "controller" && key != "ok" &&
        !sim::findMetric(key))
      per_run.push_back(
          {{"name", key}, {"definition", ""}, {"unit", ""}, {"value", metricCell(v)}});
  return {{"joints", headers}, {"per_joint", per_joint}, {"per_run", per_run}};
}

// Frames of the paper's controller's run (or the first that finished): the free-floating system
// beside its DEM, the desired pose as a ghost. Null when no run finished.
nlohmann::json drawCaseFrames(const ReportCase& rc, const fs::path& case_dir,
                              graphics::render::RendererCache& renderers, bool with_animation) {
  const scenario::ControllerRun* run = framedRun(rc.runs);
  if (!run) return nullptr;
  // The still frame and the filmstrip side by side; the animation overlaid (CaseFrames.h).
  const ArmFrames frames(rc.scenario.system, run->result.trace, caseFrameOptions(rc.scenario),
                         &renderers);
  const std::vector<FilmstripInstant> instants = filmstripInstants(
      run->result.trace, edgeTimes(rc.scenario), scenario::disturbanceOnset(rc.scenario));
  const std::string controller = control::nameOf(run->controller);
  const std::string who = " (" + controller + ")";
  const std::string ghost = frames.hasDesired() ? ", the desired pose as a faint ghost" : "";
  const std::string strip =
      "Poses at the run's telling instants (start, reference edges, disturbance onset, peak "
      "overshoot or error, settling; halfway between them when there are fewer than six)" +
      who + ".";
  if (!with_animation) {
    // writeAll's still frame and filmstrip, without its animation.
    const ArmFrameFiles files{controller + "-frame.png", controller + "-filmstrip.png", ""};
    fs::create_directories(case_dir / "frames");
    base::writeFileAtomic(case_dir / "frames" / files.frame,
                          graphics::raster::encodePng(frames.frame(frames.middleRow())));
    base::writeFileAtomic(case_dir / "frames" / files.filmstrip,
                          graphics::raster::encodePng(frames.filmstrip(instants)));
    return {{"frame", figureContext(case_dir, "frames/" + files.frame, "arm frame" + who,
                                    "Mid-run: the free-floating system (left) and its DEM (right)" +
                                        ghost + ", C0 marked" + who + ".",
                                    kFrameDensity)},
            {"filmstrip", figureContext(case_dir, "frames/" + files.filmstrip, "filmstrip" + who,
                                        strip, kFrameDensity)}};
  }
  const ArmFrameOptions moving = caseAnimationOptions(rc.scenario);
  const ArmFrames overlay(rc.scenario.system, run->result.trace, moving, &renderers);
  const ArmFrameFiles files = frames.writeAll(case_dir / "frames", controller, &overlay, &instants);
  return {{"frame", figureContext(case_dir, "frames/" + files.frame, "arm frame" + who,
                                  "Mid-run: the free-floating system (left) and its DEM (right)" +
                                      ghost + ", C0 marked" + who + ".",
                                  kFrameDensity)},
          {"filmstrip", figureContext(case_dir, "frames/" + files.filmstrip, "filmstrip" + who,
                                      strip, kFrameDensity)},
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
nlohmann::json comparisonSection(const nlohmann::json& runs, const graphics::plot::Fonts& fonts,
                                 const fs::path& dir, bool with_figures) {
  std::vector<std::string> cases, controllers;
  std::size_t joint_count = 0;
  for (const auto& r : runs) {
    // Open-loop runs have no tracking metrics: nothing to compare.
    if (r["controller"] == control::nameOf(control::ControllerKind::OpenLoop)) continue;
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
      cells.push_back(sci(maxOverJoints(*r, "steady_state_error_tail")));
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
    bars.push_back({"iae" + j, "IAE of joint " + j, "IAE" + graphics::plot::subscript(std::stoi(j)),
                    "rad s", [&, j](const nlohmann::json& r) { return joint(r, j, "iae"); }});
  for (const auto& j : joints)
    bars.push_back({"overshoot" + j, "overshoot of joint " + j, "overshoot", "%",
                    [&, j](const nlohmann::json& r) { return joint(r, j, "overshoot_pct"); }});
  bars.push_back({"peak-torque", "peak torque", "max |\u03c4|", "N m",
                  [&](const nlohmann::json& r) { return maxOverJoints(r, "peak_torque"); }});
  bars.push_back({"effort", "control effort", "\u222b\u03c4\u1d40\u03c4 dt", "N\u00b2 m\u00b2 s",
                  [&](const nlohmann::json& r) { return number(r["effort"]); }});
  nlohmann::json figures = nlohmann::json::array();
  if (!cases.empty() && with_figures)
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
  for (const auto& j : joints) headers.push_back("IAE" + graphics::plot::subscript(std::stoi(j)));
  for (const auto& j : joints)
    headers.push_back("overshoot" + graphics::plot::subscript(std::stoi(j)) + " %");
  for (const char* h : {"steady-state error", "peak |\u03c4|", "effort", "chattering",
                        "base rotation", "recovery (s)"})
    headers.push_back(h);
  nlohmann::json section = {{"headers", headers}, {"rows", rows}, {"figures", figures}};
  if (!with_figures) section["note"] = kNoFiguresHere;
  return section;
}

// One sentence for each part the report was written without (the model section's is the
// index's own).
nlohmann::json pageNotes(const ReportParts& parts) {
  nlohmann::json notes = nlohmann::json::array();
  if (!parts.figures) notes.push_back(kNoFigures);
  if (!parts.frames) notes.push_back(kNoFrames);
  if (parts.frames && !parts.animation) notes.push_back(kNoAnimation);
  return notes;
}

// What one case contributes to the index and the summary.
struct CaseOutput {
  nlohmann::json scenario, index;
  std::vector<nlohmann::json> runs;
};

// Whether a run gets the per-run figures: every listed controller, or those of figures_for.
bool getsFigures(const scenario::Scenario& sc, control::ControllerKind controller) {
  const auto& only = sc.report.figures_for;
  return !only || std::find(only->begin(), only->end(), controller) != only->end();
}

// The figures of an open-loop run beyond the paper's set (RunFigureRegistry.h).
void writeOpenLoopFigures(const scenario::Scenario& sc, const sim::Trace& trace,
                          const graphics::plot::Fonts& fonts, const fs::path& case_dir,
                          nlohmann::json& figures) {
  const std::string open_loop = control::nameOf(control::ControllerKind::OpenLoop);
  for (const std::string& name : openLoopFigureNames(sc))
    figures.push_back(saveFigureJson(drawRunFigure(name, sc, open_loop, trace), fonts, case_dir,
                                     open_loop, name, runFigureCaption(name, sc, open_loop)));
}

// A case's folder but its frames and its page: what the page and the index are made from.
struct CaseDraft {
  CaseOutput out;
  nlohmann::json page;  // the case page's content but its frames
};

// Writes one case's data, its per-run figures, its comparisons and its resolved scenario.
CaseDraft writeCaseFolder(const ReportCase& rc, const std::string& folder, const fs::path& dir,
                          const graphics::plot::Fonts& fonts, const PartProgress& progress,
                          const ReportParts& parts) {
  CaseOutput out;
  const scenario::Scenario& sc = rc.scenario;
  const fs::path case_dir = dir / folder;
  out.scenario = nlohmann::json(
      {{"name", sc.name}, {"source", sc.source}, {"sha256", base::sha256Hex(rc.toml)}});
  // The arm's URDF is part of the input: its own hash beside the scenario's.
  if (sc.urdf)
    out.scenario["urdf"] = {{"source", sc.urdf->source},
                            {"sha256", base::sha256Hex(sc.urdf->text)}};
  if (sc.estimate_urdf)
    out.scenario["estimate_urdf"] = {{"source", sc.estimate_urdf->source},
                                     {"sha256", base::sha256Hex(sc.estimate_urdf->text)}};
  const std::vector<std::string> joints = jointKeys(sc.system.armLinkCount());
  nlohmann::json case_runs = nlohmann::json::array(), index_runs = nlohmann::json::array();
  std::vector<LabeledTrace> labeled;
  bool case_ok = true;
  const std::optional<std::string> sampled_warning = fullRateDrawingReason(sc);
  const auto drawn = [&](const scenario::ControllerRun& run) -> const sim::Trace& {
    return sampled_warning && run.result.full_rate.rowCount() > 1 ? run.result.full_rate
                                                                  : run.result.trace;
  };
  for (const scenario::ControllerRun& run : rc.runs) {
    const std::string name = control::nameOf(run.controller);  // its folder, as files name it
    progress(sc.name + " / " + name, ReportStage::Write);
    const bool open_loop = control::traitsOf(run.controller).open_loop;
    const fs::path run_dir = case_dir / name;
    fs::create_directories(run_dir);
    base::writeFileAtomic(run_dir / "trace.csv", run.result.trace.toCsv());
    nlohmann::json m = metricsJson(sc.name, name, run.result.ok, run.result.failure, run.metrics);
    base::writeFileAtomic(run_dir / "metrics.json", metricsFile(m).dump(2) + "\n");
    out.runs.push_back(m);
    case_ok = case_ok && run.result.ok;
    if (run.result.ok && !open_loop) labeled.push_back({name, &drawn(run)});

    nlohmann::json figures = nlohmann::json::array(), figure_notes = nlohmann::json::array();
    if (!parts.figures) {
      if (run.result.ok) figure_notes.push_back(kNoFiguresHere);
    } else if (getsFigures(sc, run.controller) && run.result.ok) {
      progress(sc.name + " / " + name, ReportStage::Plot);
      const RunInfo info = runInfoOf(sc, name);
      if (open_loop) writeOpenLoopFigures(sc, run.result.trace, fonts, case_dir, figures);
      for (RunFigure which : applicableRunFigures(name, drawn(run), info)) {
        graphics::plot::saveFigure(runFigure(which, drawn(run), info), fonts, run_dir / figureStem(which),
                         kFigureDensity);
        const std::string caption = figureCaption(which, info);
        figures.push_back(
            figureJson(case_dir, name + "/" + figureStem(which) + ".png", caption, caption));
      }
      for (const std::string& note : leftOutNotes(name)) figure_notes.push_back(note);
      if (sampled_warning && !open_loop)
        figure_notes.push_back("Sampled control: " + *sampled_warning + ".");
    } else if (run.result.ok) {
      const std::string listed = control::joinedNames(*sc.report.figures_for);
      figure_notes.push_back("No per-run figures for " + name +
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
      sse.push_back(sci(jv(j, "steady_state_error_tail")));
    }
    index_runs.push_back({{"controller", name},
                          {"ok", run.result.ok},
                          {"iae", iae},
                          {"overshoot", overshoot},
                          {"sse", sse},
                          {"peak_torque", fixed(maxOverJoints(m, "peak_torque"), 2)}});
    nlohmann::json case_run = {
        {"controller", name},
        {"ok", run.result.ok},
        {"failure", run.result.ok ? nlohmann::json(nullptr) : nlohmann::json(run.result.failure)},
        {"trace_csv", name + "/trace.csv"},
        {"metrics_json", name + "/metrics.json"},
        {"figures", figures},
        {"metrics", metricTables(m)}};
    if (!figure_notes.empty()) case_run["figure_notes"] = figure_notes;
    if (open_loop)
      case_run["metrics_note"] =
          "The torques are prescribed: there is no reference, so no tracking metric (IAE, "
          "overshoot, effort and the others of docs/metrics.md measure a controller); "
          "metrics.json has them as null.";
    case_runs.push_back(case_run);
  }
  progress(sc.name, ReportStage::Compare);
  nlohmann::json comparison = nlohmann::json::array();
  if (!labeled.empty() && rc.runs.size() > 1 && parts.figures)
    for (const WrittenFigure& w : writeComparisonFigures(
             labeled, sc.name, {"e", "u", "S", "V", "base_yaw"}, {}, fonts, case_dir))
      comparison.push_back(figureJson(case_dir, w.png, w.caption, w.caption));
  fs::create_directories(case_dir);
  base::writeFileAtomic(case_dir / "scenario.toml", scenario::resolvedScenarioToml(sc));
  nlohmann::json case_page = {
      {"title", sc.name + " \u2014 spacearm reproduction report"},
      {"index_page", "../index.html"},
      {"case", {{"name", sc.name}, {"description", sc.description}, {"source", sc.source}}},
      {"scenario", scenarioSection(sc, "scenario.toml")},
      {"comparison_figures", comparison},
      {"runs", case_runs}};
  if (rc.runs.size() <= 1)
    case_page["comparison_note"] = "One run: there is nothing to compare it with.";
  else if (!parts.figures)
    case_page["comparison_note"] = kNoFiguresHere;
  const nlohmann::json notes = pageNotes(parts);
  if (!notes.empty()) case_page["page_notes"] = notes;
  out.index = nlohmann::json({{"name", sc.name},
                              {"description", sc.description},
                              {"page", folder + "/index.html"},
                              {"ok", case_ok},
                              {"joints", joints},
                              {"runs", index_runs}});
  return {std::move(out), std::move(case_page)};
}

// The case folders: the case names, which the loader has checked to be safe folder names
// (CaseName.h) and the caller to be distinct; checked again here, before anything is written.
std::vector<std::string> caseFolders(const std::vector<ReportCase>& cases) {
  std::vector<std::string> folders;
  for (const ReportCase& rc : cases) {
    const std::string& folder = rc.scenario.name;
    if (const auto problem = scenario::caseNameProblem(folder))
      throw std::invalid_argument("ReportWriter: case name \"" + folder + "\" " + *problem);
    for (const auto& f : folders)
      if (scenario::caseNameKey(f) == scenario::caseNameKey(folder))
        throw std::invalid_argument("ReportWriter: two cases named \"" + folder + "\"");
    folders.push_back(folder);
  }
  return folders;
}

// The claims audit on the runs and the model section's equivalence measures.
nlohmann::json claimsJson(const ReportInput& in, const nlohmann::json& summary_model) {
  study::ModelClaimsEvidence model_evidence;
  if (summary_model.contains("equivalence_max_dq")) {
    model_evidence.equivalence_max_dq = summary_model["equivalence_max_dq"].get<double>();
    model_evidence.equivalence_max_dee = summary_model["equivalence_max_dee"].get<double>();
  }
  nlohmann::json claims = nlohmann::json::array();
  std::optional<study::RobustnessClaimsEvidence> robustness;
  if (in.robustness) robustness = robustnessClaimsEvidence(*in.robustness, in.cases);
  for (const study::Claim& c :
       study::auditClaims(auditedRuns(in.cases), model_evidence, robustness))
    claims.push_back({{"claim", c.claim},
                      {"evidence", c.evidence},
                      {"verdict", toString(c.verdict)},
                      {"verdict_class", study::badgeClass(c.verdict)}});
  return claims;
}

// A section's verification runs, once it is written.
void letGo(ModelEvidence& e) {
  e.free_floating = sim::Trace();
  e.dem = sim::Trace();
  e.coast = sim::Trace();
}

nlohmann::json readingsJson() {
  nlohmann::json readings = nlohmann::json::array();
  for (const Reading& r : readingsOfThePaper())
    readings.push_back({{"where", r.where}, {"reading", r.reading}, {"reason", r.reason}});
  return readings;
}

}  // namespace

std::optional<std::string> fullRateDrawingReason(const scenario::Scenario& sc) {
  return sc.sample_rate ? sim::sampledOutputWarning(sc.run.output_interval, *sc.sample_rate)
                        : std::nullopt;
}

struct ReportWriter::Impl {
  ReportInput& in;
  const fs::path dir;
  const PartProgress progress;
  const Pages pages;
  const std::vector<std::string> folders;
  // What the parts give the index and the summary, each in its own slot.
  std::vector<CaseDraft> cases;        // in case order
  std::vector<nlohmann::json> frames;  // each case's frames section (null: none)
  nlohmann::json model, summary_model, fuzzy;
  std::vector<nlohmann::json> systems, summary_systems;  // in the order of in.systems
  nlohmann::json robustness, summary_robustness;         // null without the study
  nlohmann::json comparison;                             // writeComparison's

  Impl(ReportInput& input, fs::path d, PartProgress p)
      : in(input),
        dir(std::move(d)),
        progress(std::move(p)),
        folders(caseFolders(input.cases)),
        cases(input.cases.size()),
        frames(input.cases.size()),
        systems(input.systems.size()),
        summary_systems(input.systems.size()) {}
};

ReportWriter::ReportWriter(ReportInput& input, fs::path dir, PartProgress progress)
    : impl_(std::make_unique<Impl>(input, std::move(dir), std::move(progress))) {}

ReportWriter::~ReportWriter() = default;

void ReportWriter::writeModelSection(ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.parts.model_section) return;
  m.progress("model", ReportStage::Plot);
  m.model = modelSection(m.in.model, thread.fonts, m.dir, m.in.parts.figures, m.summary_model);
  letGo(m.in.model);
}

void ReportWriter::writeFuzzySection(ThreadResources& thread) {
  Impl& m = *impl_;
  m.progress("fuzzy", ReportStage::Plot);
  static const scenario::Scenario kDefaults;  // no case: the default fuzzy constants
  m.fuzzy = fuzzySection(m.in.cases.empty() ? kDefaults : m.in.cases.front().scenario, thread.fonts,
                         m.dir, m.in.parts.figures);
}

void ReportWriter::writeSystemSection(std::size_t system, ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.parts.model_section) return;
  SystemEvidence& s = m.in.systems.at(system);
  m.progress(s.cases.front(), ReportStage::Plot);
  m.systems[system] =
      systemSection(s, thread.fonts, m.dir, m.in.parts.figures, m.summary_systems[system]);
  letGo(s.evidence);
}

void ReportWriter::writeRobustnessSection(ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.robustness) return;
  m.progress("robustness", ReportStage::Plot);
  m.robustness = robustnessSection(*m.in.robustness, m.in.cases, thread.fonts, m.dir,
                                   m.in.parts.figures, m.summary_robustness);
}

void ReportWriter::writeComparison(ThreadResources& thread) {
  Impl& m = *impl_;
  m.progress("comparison", ReportStage::Plot);
  nlohmann::json runs = nlohmann::json::array();
  for (const ReportCase& rc : m.in.cases)
    for (const scenario::ControllerRun& run : rc.runs)
      runs.push_back(metricsJson(rc.scenario.name, control::nameOf(run.controller), run.result.ok,
                                 run.result.failure, run.metrics));
  m.comparison = comparisonSection(runs, thread.fonts, m.dir, m.in.parts.figures);
}

void ReportWriter::writeCaseData(std::size_t c, ThreadResources& thread) {
  Impl& m = *impl_;
  m.cases.at(c) =
      writeCaseFolder(m.in.cases[c], m.folders[c], m.dir, thread.fonts, m.progress, m.in.parts);
}

void ReportWriter::writeCaseFrames(std::size_t c, ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.parts.frames) return;
  const ReportCase& rc = m.in.cases.at(c);
  m.progress(rc.scenario.name, ReportStage::Render);
  m.frames[c] = drawCaseFrames(rc, m.dir / m.folders[c], thread.renderers, m.in.parts.animation);
}

void ReportWriter::writeCasePage(std::size_t c) {
  Impl& m = *impl_;
  nlohmann::json& page = m.cases.at(c).page;
  if (!m.frames[c].is_null()) page["frames"] = m.frames[c];
  if (m.in.parts.pages)
    base::writeFileAtomic(m.dir / m.folders[c] / "index.html", m.pages.renderCase(page));
  for (scenario::ControllerRun& run : m.in.cases[c].runs) {
    run.result.trace = run.result.trace.lastRow();
    run.result.full_rate = sim::Trace();
  }
}

nlohmann::json ReportWriter::finish() {
  Impl& m = *impl_;
  const ReportInput& in = m.in;
  const fs::path& dir = m.dir;
  nlohmann::json runs = nlohmann::json::array();
  nlohmann::json scenarios = nlohmann::json::array();
  nlohmann::json cases_index = nlohmann::json::array();
  for (const CaseDraft& d : m.cases) {
    const CaseOutput& o = d.out;
    scenarios.push_back(o.scenario);
    cases_index.push_back(o.index);
    for (auto& r : o.runs) runs.push_back(r);
  }

  const nlohmann::json& comparison = m.comparison;
  const nlohmann::json claims = claimsJson(in, m.summary_model);

  nlohmann::json prov = base::provenance();
  prov["scenarios"] = scenarios;
  nlohmann::json index = {
      {"title", "spacearm: a checked reproduction of Kharabian (2014)"},
      {"subtitle",
       "Fuzzy sliding-mode-PID control of a free-floating space manipulator through its "
       "dynamically equivalent manipulator"},
      {"claims", claims},
      {"fuzzy", m.fuzzy},
      {"cases", cases_index},
      {"comparison", comparison},
      {"readings", readingsJson()},
      {"provenance", prov}};
  if (in.parts.model_section)
    index["model"] = m.model;
  else
    index["model_note"] = kNoModelSection;
  // Left out when every case simulates the paper's system (the page then has no such section),
  // and without the model section (its checks were not made).
  if (in.parts.model_section && !m.systems.empty()) index["beyond"] = {{"systems", m.systems}};
  if (in.robustness) index["robustness"] = m.robustness;
  const nlohmann::json notes = pageNotes(in.parts);
  if (!notes.empty()) index["page_notes"] = notes;
  if (in.parts.pages) {
    m.progress("index", ReportStage::Write);
    base::writeFileAtomic(dir / "index.html", m.pages.renderIndex(index));
  }

  nlohmann::json summary;
  summary["format_version"] = base::kFormatVersion;
  summary["program"] = base::provenance();
  summary["scenarios"] = scenarios;
  summary["claims"] = claims;
  // Null without the model section (its runs were not made).
  summary["model"] = in.parts.model_section ? m.summary_model : nlohmann::json(nullptr);
  summary["systems"] =
      in.parts.model_section ? nlohmann::json(m.summary_systems) : nlohmann::json(nullptr);
  // Null when the report has no robustness and tuning section.
  summary["robustness"] = in.robustness ? m.summary_robustness : nlohmann::json(nullptr);
  summary["runs"] = runs;
  base::writeFileAtomic(dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace spacearm::report
