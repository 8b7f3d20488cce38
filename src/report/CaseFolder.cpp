// One case's folder, run by run: data, figures, comparisons, frames, and its page's view.
#include "report/CaseFolder.h"

#include <algorithm>
#include <functional>

#include "base/AtomicFile.h"
#include "base/InputFile.h"
#include "base/Sha256.h"
#include "control/ControllerKind.h"
#include "graphics/plot/Output.h"
#include "report/MetricsJson.h"
#include "report/RunPlotData.h"
#include "report/TraceColumns.h"
#include "report/cache/PartFigures.h"
#include "report/cache/RunCache.h"
#include "report/figures/FigureSlots.h"
#include "report/figures/RunFigureChoice.h"
#include "report/figures/RunFigureRegistry.h"
#include "report/figures/RunFigures.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/CaseFrames.h"
#include "report/frames/FilmstripInstants.h"
#include "report/pages/FigureContext.h"
#include "report/pages/Pages.h"
#include "report/sections/ScenarioSection.h"
#include "report/sections/SectionParts.h"
#include "scenario/ScenarioWriter.h"
#include "sim/ControlledDrive.h"
#include "tune/PidStability.h"

namespace spacearm::report {

namespace fs = std::filesystem;

namespace {

std::vector<double> edgeTimes(const scenario::Scenario& sc) {
  std::vector<double> all;
  for (const auto& r : sc.references)
    for (const auto& e : r.edges()) all.push_back(e.time);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

// The case as summary.json and the provenance name it: its source and the hash of its text.
ScenarioSourceView caseScenarioSource(const ReportCase& rc) {
  const scenario::Scenario& sc = rc.scenario;
  ScenarioSourceView v{sc.name, sc.source, base::sha256Hex(rc.toml), std::nullopt, std::nullopt};
  // The arm's URDF is part of the input: its own hash beside the scenario's.
  if (sc.urdf) v.urdf = SourceFileView{sc.urdf->source, base::sha256Hex(sc.urdf->text)};
  if (sc.estimate_urdf)
    v.estimate_urdf =
        SourceFileView{sc.estimate_urdf->source, base::sha256Hex(sc.estimate_urdf->text)};
  return v;
}

// Whether a run gets the per-run figures: every listed controller, or those of figures_for.
bool getsFigures(const scenario::Scenario& sc, control::ControllerKind controller) {
  const auto& only = sc.report.figures_for;
  return !only || std::find(only->begin(), only->end(), controller) != only->end();
}

// The figures of an open-loop run beyond the paper's set (RunFigureRegistry.h).
void writeOpenLoopFigures(const scenario::Scenario& sc, const sim::Trace& trace,
                          const graphics::plot::Fonts& fonts, const fs::path& case_dir,
                          std::vector<FigureView>& figures) {
  const std::string open_loop = control::nameOf(control::ControllerKind::OpenLoop);
  for (const std::string& name : openLoopFigureNames(sc))
    figures.push_back(saveFigureView(drawRunFigure(name, sc, open_loop, trace), fonts, case_dir,
                                     open_loop, name, runFigureCaption(name, sc, open_loop)));
}

// Writes the run's trace.csv and metrics.json into run_dir; returns its metrics (the file's
// content but its provenance).
nlohmann::json writeRunData(const scenario::Scenario& sc, const scenario::ControllerRun& run,
                            const fs::path& run_dir) {
  fs::create_directories(run_dir);
  base::writeFileAtomic(run_dir / "trace.csv", run.result.trace.toCsv());
  if (hasJointNames(sc.system))
    base::writeFileAtomic(run_dir / "trace-columns.json",
                          traceColumnsJson(run.result.trace.columns(), sc.system).dump(2) + "\n");
  nlohmann::json m = metricsJson(sc.name, control::nameOf(run.controller), run.result.ok,
                                 run.result.failure, run.metrics, sc.system.joint_names);
  m["verdict"] = verdictJson(run.verdict);
  base::writeFileAtomic(run_dir / "metrics.json", metricsFile(m).dump(2) + "\n");
  return m;
}

// The run on its case's page but its figures.
CaseRunView caseRunView(const scenario::ControllerRun& run,
                        const model::ManipulatorParameters& system) {
  const std::string name = control::nameOf(run.controller);
  CaseRunView v;
  v.controller = name;
  v.ok = run.result.ok;
  if (!run.result.ok) v.failure = run.result.failure;
  v.trace_csv = name + "/trace.csv";
  v.metrics_json = name + "/metrics.json";
  v.metrics = metricTableView(run, system);
  v.verdict = sim::verdictSummary(run.verdict);
  v.verdict_class = "run-" + sim::verdictKey(run.verdict.verdict);
  // A failed run's failure has its own line.
  if (run.result.ok) v.verdict_reasons = run.verdict.reasons;
  if (control::traitsOf(run.controller).open_loop)
    v.metrics_note =
        "The torques are prescribed: there is no reference, so no tracking metric (IAE, "
        "overshoot, effort and the others of docs/metrics.md measure a controller); "
        "metrics.json has them as null.";
  return v;
}

// What the per-run figures are drawn from, and why (fullRateDrawingReason).
struct Drawing {
  std::optional<std::string> sampled_warning;
  const sim::Trace& of(const scenario::ControllerRun& run) const {
    return sampled_warning && run.result.full_rate.rowCount() > 1 ? run.result.full_rate
                                                                  : run.result.trace;
  }
};

// Saves the run's figures (those that apply to it) and adds them to its view, with the notes on
// those it has not.
void addRunFigures(const scenario::Scenario& sc, const scenario::ControllerRun& run,
                   const Drawing& drawing, const graphics::plot::Fonts& fonts,
                   const fs::path& case_dir, const PartProgress& progress, const ReportParts& parts,
                   CaseRunView& v) {
  if (!run.result.ok) return;
  const std::string& name = v.controller;
  const bool open_loop = control::traitsOf(run.controller).open_loop;
  if (!parts.figures) {
    v.figure_notes.push_back(kNoFiguresHere);
  } else if (getsFigures(sc, run.controller)) {
    progress(sc.name + " / " + name, ReportStage::Plot);
    const RunInfo info = runInfoOf(sc, name);
    // gjm-rmrc over a joint law other than ctc has that law's S and gains to show.
    const std::string law = figureLaw(sc.control, name);
    if (open_loop) writeOpenLoopFigures(sc, run.result.trace, fonts, case_dir, v.figures);
    const sim::Trace& drawn = drawing.of(run);
    for (RunFigure which : applicableRunFigures(name, drawn, info, law)) {
      graphics::plot::saveFigure(runFigure(which, drawn, info), fonts,
                                 case_dir / name / figureStem(which), kFigureDensity);
      const std::string caption = figureCaption(which, info);
      v.figures.push_back(
          plotFigure(case_dir, name + "/" + figureStem(which) + ".png", caption, caption));
    }
    for (const std::string& note : leftOutNotes(name, law)) v.figure_notes.push_back(note);
    if (drawing.sampled_warning && !open_loop)
      v.figure_notes.push_back("Sampled control: " + *drawing.sampled_warning + ".");
  } else {
    const std::string listed = control::joinedNames(*sc.report.figures_for);
    v.figure_notes.push_back("No per-run figures for " + name +
                             ": the scenario's [report] figures_for names " + listed +
                             " alone. The comparison figures below show every controller.");
  }
}

// The case's comparison figures of its closed-loop runs that finished, or why there are none.
void addCaseComparison(const ReportCase& rc, const std::vector<LabeledTrace>& labeled,
                       const graphics::plot::Fonts& fonts, const fs::path& case_dir,
                       const ReportParts& parts, CasePageView& page) {
  if (!labeled.empty() && rc.runs.size() > 1 && parts.figures)
    for (const WrittenFigure& w :
         writeComparisonFigures(labeled, rc.scenario.name, {"e", "u", "S", "V", "base_yaw"}, {},
                                fonts, case_dir, rc.scenario.system.joint_names))
      page.comparison_figures.push_back(plotFigure(case_dir, w.png, w.caption, w.caption));
  if (rc.runs.size() <= 1)
    page.comparison_note = "One run: there is nothing to compare it with.";
  else if (!parts.figures)
    page.comparison_note = kNoFiguresHere;
}

// The case's page and its index entry but their runs.
CaseDraft caseDraft(const ReportCase& rc, const std::string& folder, const ReportParts& parts,
                    const ReportFraming& framing) {
  const scenario::Scenario& sc = rc.scenario;
  CaseDraft d;
  d.out.scenario = caseScenarioSource(rc);
  d.out.index.name = sc.name;
  d.out.index.description = sc.description;
  d.out.index.page = folder + "/index.html";
  const std::size_t joints = sc.system.armLinkCount();
  d.out.index.worst_joint = joints > kJointColumnsUpTo;
  d.out.index.joints = jointKeys(d.out.index.worst_joint ? 0 : joints);
  if (!framing.reproduction) {
    d.page.index_kicker = "Study report";
    d.page.index_label = "study report";
  }
  d.page.title = sc.name + " \u2014 spacearm " + d.page.index_label;
  d.page.index_page = "../index.html";
  d.page.case_name = sc.name;
  d.page.description = sc.description;
  d.page.source = sc.source;
  d.page.scenario = scenarioSection(sc, "scenario.toml");
  d.page.page_notes = pageNotes(parts);
  return d;
}

}  // namespace

std::optional<std::string> fullRateDrawingReason(const scenario::Scenario& sc) {
  return sc.sample_rate ? sim::sampledOutputWarning(sc.run.output_interval, *sc.sample_rate)
                        : std::nullopt;
}

CaseDraft writeCaseFolder(const ReportCase& rc, const std::string& folder, const fs::path& dir,
                          const graphics::plot::Fonts& fonts, const PartProgress& progress,
                          const ReportParts& parts, const ReportFraming& framing) {
  const scenario::Scenario& sc = rc.scenario;
  const fs::path case_dir = dir / folder;
  CaseDraft d = caseDraft(rc, folder, parts, framing);
  const Drawing drawing{fullRateDrawingReason(sc)};
  std::vector<LabeledTrace> labeled;
  for (const scenario::ControllerRun& run : rc.runs) {
    const std::string name = control::nameOf(run.controller);  // its folder, as files name it
    progress(sc.name + " / " + name, ReportStage::Write);
    d.out.runs.push_back(writeRunData(sc, run, case_dir / name));
    d.out.index.ok = d.out.index.ok && run.result.ok;
    if (run.result.ok && !control::traitsOf(run.controller).open_loop)
      labeled.push_back({name, &drawing.of(run)});
    CaseRunView v = caseRunView(run, sc.system);
    if (run.controller == control::ControllerKind::Pid) v.gain_note = tune::pidStabilityWarning(sc);
    addRunFigures(sc, run, drawing, fonts, case_dir, progress, parts, v);
    if (parts.interactive && parts.pages) {
      const nlohmann::json plots = runPlotData(run.result.trace);
      if (!plots.is_null()) v.plot_data = scriptText(plots);
    }
    d.out.index.runs.push_back(indexRunView(run, sc.system.armLinkCount(), sc.system));
    d.page.runs.push_back(std::move(v));
  }
  d.out.index.verdict = sim::verdictText(caseVerdict(rc.runs));
  d.out.index.verdict_class = "run-" + sim::verdictKey(caseVerdict(rc.runs));
  progress(sc.name, ReportStage::Compare);
  addCaseComparison(rc, labeled, fonts, case_dir, parts, d.page);
  if (parts.interactive && parts.pages) d.page.script_dir = "../js/";
  fs::create_directories(case_dir);
  base::writeFileAtomic(case_dir / "scenario.toml", scenario::resolvedScenarioToml(sc));
  return d;
}

namespace {

// No frame file the cache keeps is larger (an animation of a long run is a few MiB).
constexpr std::size_t kMaxFrameFile = std::size_t{1} << 30;

// The key of a case's frames: the part, its option, and every run of the case (which of them is
// framed follows from their results); none without a cache or when a run failed.
std::optional<std::string> framesKey(const ReportCase& rc, bool with_animation,
                                     const RunCache* cache) {
  if (!cache) return std::nullopt;
  const std::optional<std::vector<std::string>> runs = caseRunKeys(rc, *cache);
  if (!runs) return std::nullopt;
  return cache->partKey(with_animation ? "case frames with animation" : "case frames", *runs);
}

// The frame files from the cache (written as drawn), else drawn by `draw` and kept.
ArmFrameFiles cachedFrameFiles(const ReportCase& rc, const fs::path& dir, bool with_animation,
                               RunCache* cache, const std::function<ArmFrameFiles()>& draw) {
  const std::optional<std::string> key = framesKey(rc, with_animation, cache);
  const std::size_t count = with_animation ? 3 : 2;
  if (key)
    if (std::optional<std::vector<DrawnFile>> kept = cache->loadFiles(*key);
        kept && kept->size() == count) {
      fs::create_directories(dir);
      for (const DrawnFile& f : *kept) base::writeFileAtomic(dir / f.name, f.bytes);
      return {(*kept)[0].name, (*kept)[1].name, with_animation ? (*kept)[2].name : ""};
    }
  const ArmFrameFiles files = draw();
  if (key) {
    std::vector<DrawnFile> drawn;
    for (const std::string* name : {&files.frame, &files.filmstrip, &files.animation})
      if (!name->empty()) drawn.push_back({*name, base::readInputFile(dir / *name, kMaxFrameFile)});
    cache->storeFiles(*key, drawn);
  }
  return files;
}

}  // namespace

std::optional<FramesSectionView> drawCaseFrames(const ReportCase& rc, const fs::path& case_dir,
                                                graphics::render::RendererCache& renderers,
                                                bool with_animation, bool with_replay,
                                                RunCache* cache) {
  const scenario::ControllerRun* run = framedRun(rc.runs);
  if (!run) return std::nullopt;
  // The still frame and the filmstrip side by side; the animation overlaid (CaseFrames.h).
  const ArmFrames frames(rc.scenario.system, run->result.trace, caseFrameOptions(rc.scenario),
                         &renderers);
  const std::vector<FilmstripInstant> instants = filmstripInstants(
      run->result.trace, edgeTimes(rc.scenario), scenario::disturbanceOnset(rc.scenario),
      run->verdict.verdict == sim::Verdict::Settled);
  const std::string controller = control::nameOf(run->controller);
  const ArmFrameFiles files = cachedFrameFiles(rc, case_dir / "frames", with_animation, cache, [&] {
    std::optional<ArmFrames> overlay;
    if (with_animation)
      overlay.emplace(rc.scenario.system, run->result.trace, caseAnimationOptions(rc.scenario),
                      &renderers);
    return frames.writeAll(case_dir / "frames", controller, overlay ? &*overlay : nullptr,
                           &instants);
  });
  const std::string who = " (" + controller + ")";
  const std::string ghost = frames.hasDesired() ? ", the desired pose as a faint ghost" : "";
  FramesSectionView section;
  section.frame = figureContext(case_dir, "frames/" + files.frame, "arm frame" + who,
                                "Mid-run: the free-floating system (left) and its DEM (right)" +
                                    ghost + ", C0 marked" + who + ".",
                                kFrameDensity);
  section.filmstrip =
      figureContext(case_dir, "frames/" + files.filmstrip, "filmstrip" + who,
                    "Poses at the run's telling instants (start, reference edges, disturbance "
                    "onset, peak overshoot or error, settling; halfway between them when there "
                    "are fewer than six)" +
                        who + ".",
                    kFrameDensity);
  if (with_animation)
    section.animation =
        figureContext(case_dir, "frames/" + files.animation, "animation" + who,
                      "The whole run, animated (WebP): the DEM as a green ghost over the "
                      "free-floating system" +
                          who + ".",
                      kFrameDensity);
  if (with_replay) section.replay = scriptText(frames.replay(run->result.trace, kReplayInstants));
  return section;
}

}  // namespace spacearm::report
