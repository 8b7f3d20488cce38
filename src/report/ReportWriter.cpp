// Lays out the report folder and fills it, part by part, in a fixed order (byte-identical output).
#include "report/ReportWriter.h"

#include <optional>

#include "base/AtomicFile.h"
#include "base/FormatVersion.h"
#include "base/Provenance.h"
#include "report/ReportScripts.h"
#include "report/audit/AuditedRuns.h"
#include "report/audit/Readings.h"
#include "report/cache/PartFigures.h"
#include "report/figures/FuzzyFigures.h"
#include "report/pages/Pages.h"
#include "report/sections/ComparisonSection.h"
#include "report/sections/ModelSection.h"
#include "report/sections/RobustnessSection.h"
#include "report/sections/SectionParts.h"
#include "report/sections/StudySystems.h"
#include "scenario/CaseName.h"
#include "study/Claims.h"

namespace spacearm::report {

namespace fs = std::filesystem;

namespace {

// What the index says in place of the model section when the report is written without it.
const char* kNoModelSection =
    "This report was written without the model section (spacearm report --no-model-section): "
    "the open-loop runs that check the DEM's equivalence and the conservation laws were not "
    "made (nor those of the systems beyond the paper's), so the Section 2 equivalence claim is not "
    "audited.";

FuzzySectionView fuzzySection(const scenario::Scenario& sc, const graphics::plot::Fonts& fonts,
                              const fs::path& dir, bool with_figures) {
  FuzzySectionView v;
  if (!with_figures) {
    v.notes = {kNoFiguresHere};
    return v;
  }
  const std::pair<FuzzyOutput, const char*> outputs[] = {
      {FuzzyOutput::KPN, "kpn"}, {FuzzyOutput::KDN, "kdn"}, {FuzzyOutput::Alpha, "alpha"}};
  for (const auto& [which, stem] : outputs)
    v.figures.push_back(saveFigureView(
        fuzzySurfaceFigure(sc.control.fuzzy, which), fonts, dir, "fuzzy", stem,
        "Product inference and centre-average defuzzification over the 49 rules, 7 Gaussian terms "
        "per input (sigma 0.3); white lines at the term centres."));
  return v;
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
std::vector<ClaimRowView> claimRows(const ReportInput& in,
                                    const std::optional<EvidenceSummary>& summary_model) {
  study::ModelClaimsEvidence model_evidence;
  if (summary_model) {
    model_evidence.equivalence_max_dq = summary_model->measures.max_dq;
    model_evidence.equivalence_max_dee = summary_model->measures.max_dee;
  }
  std::vector<ClaimRowView> claims;
  std::optional<study::RobustnessClaimsEvidence> robustness;
  if (in.robustness) robustness = robustnessClaimsEvidence(*in.robustness, in.cases);
  for (const study::Claim& c :
       study::auditClaims(auditedRuns(in.cases), model_evidence, robustness))
    claims.push_back(
        {c.claim, c.evidence, std::string(toString(c.verdict)), study::badgeClass(c.verdict)});
  return claims;
}

// A section's verification runs, once it is written.
void letGo(ModelEvidence& e) {
  e.free_floating = sim::Trace();
  e.dem = sim::Trace();
  e.coast = sim::Trace();
}

std::vector<ReadingView> readingViews() {
  std::vector<ReadingView> readings;
  for (const Reading& r : readingsOfThePaper()) readings.push_back({r.where, r.reading, r.reason});
  return readings;
}

// What made the report: the program and its libraries, and three.js when the report writes the
// replay's scripts (js/three.min.js), which it then holds.
nlohmann::json reportProgram(const ReportParts& parts) {
  nlohmann::json program = base::provenance();
  if (parts.pages && parts.interactive) {
    nlohmann::json three = base::threeJsDependency();
    three["licence_file"] = "js/three-LICENSE.txt";  // ReportScripts copies it there
    program["dependencies"].push_back(std::move(three));
  }
  return program;
}

}  // namespace

struct ReportWriter::Impl {
  ReportInput& in;
  const fs::path dir;
  const PartProgress progress;
  const Pages pages;
  const std::vector<std::string> folders;
  // What the parts give the index and the summary, each in its own slot.
  std::vector<CaseDraft> cases;                          // in case order
  std::vector<std::optional<FramesSectionView>> frames;  // each case's frames section
  ModelSectionView model;
  std::optional<EvidenceSummary> summary_model;  // none: the model section was not written
  FuzzySectionView fuzzy;
  std::vector<SystemSectionView> systems;             // in the order of in.systems
  std::vector<SystemSummary> summary_systems;         // likewise
  std::vector<std::optional<StudyPicture>> pictures;  // likewise (writeSystemPicture's)
  std::optional<RobustnessSectionView> robustness;    // none without the study
  nlohmann::json summary_robustness;                  // null without the study
  ComparisonView comparison;                          // writeComparison's

  // The cache's figures of a part (its name) drawn from `inputs`, with the report's options.
  PartFigureScope figuresOf(const std::string& part,
                            const std::optional<std::vector<std::string>>& inputs) const {
    return PartFigureScope(in.cache, dir, part + ", " + partOptions(in.parts, in.framing), inputs);
  }
  // The keys of every case's runs; none when a run failed.
  std::optional<std::vector<std::string>> allRunKeys() const {
    if (!in.cache) return std::nullopt;
    std::vector<std::string> keys;
    for (const ReportCase& rc : in.cases) {
      const std::optional<std::vector<std::string>> k = caseRunKeys(rc, *in.cache);
      if (!k) return std::nullopt;
      keys.insert(keys.end(), k->begin(), k->end());
    }
    return keys;
  }

  Impl(ReportInput& input, fs::path d, PartProgress p)
      : in(input),
        dir(std::move(d)),
        progress(std::move(p)),
        folders(caseFolders(input.cases)),
        cases(input.cases.size()),
        frames(input.cases.size()),
        systems(input.systems.size()),
        summary_systems(input.systems.size()),
        pictures(input.systems.size()) {}

  // The index from every part's slot.
  IndexView indexView(const std::vector<ClaimRowView>& claims,
                      const std::vector<ScenarioSourceView>& scenarios) const {
    IndexView v;
    framing(v);
    v.page_notes = pageNotes(in.parts);
    if (in.framing.paper_sections) {
      v.claims = claims;
      v.fuzzy = fuzzy;
      v.readings = readingViews();
      if (in.parts.model_section)
        v.model = model;
      else
        v.model_note = kNoModelSection;
    }
    v.provenance = provenanceView(reportProgram(in.parts));
    v.provenance.scenarios = scenarios;
    v.robustness = robustness;
    for (const CaseDraft& d : cases) v.cases.push_back(d.out.index);
    v.comparison = comparison;
    return v;
  }

  // The title, the kicker and the systems: the paper's, or the study's (ReportFraming).
  void framing(IndexView& v) const {
    if (in.framing.reproduction) {
      v.title = "spacearm: a checked reproduction of Kharabian (2014)";
      v.subtitle =
          "Fuzzy sliding-mode-PID control of a free-floating space manipulator through its "
          "dynamically equivalent manipulator";
      // Left out when every case simulates the paper's system (the page then has no such
      // section), and without the model section (its checks were not made).
      if (in.parts.model_section) v.beyond = systems;
      return;
    }
    v.kicker = "Study report";
    v.title = studyTitle(in.cases);
    v.paper_sections = in.framing.paper_sections;
    for (std::size_t i = 0; i < in.systems.size(); ++i) {
      v.study_systems.push_back(studySystemSection(in.systems[i], in.cases,
                                                   in.parts.model_section ? &systems[i] : nullptr));
      if (!pictures[i]) continue;
      v.study_systems.back().picture = pictures[i]->still;
      v.study_systems.back().view = pictures[i]->view;
      if (pictures[i]->view) v.script_dir = "js/";  // writeReportScripts writes it
    }
  }

  // summary.json: the claims, the sections' measures and every run's metrics.
  nlohmann::json summary(const std::vector<ClaimRowView>& claims,
                         const std::vector<ScenarioSourceView>& scenarios) const {
    nlohmann::json runs = nlohmann::json::array(), sources = nlohmann::json::array(),
                   systems_json = nlohmann::json::array();
    for (const CaseDraft& d : cases)
      for (const auto& r : d.out.runs) runs.push_back(r);
    for (const ScenarioSourceView& sc : scenarios) sources.push_back(toJson(sc));
    for (const SystemSummary& sy : summary_systems) systems_json.push_back(toJson(sy));
    nlohmann::json s;
    s["format_version"] = base::kFormatVersion;
    s["program"] = reportProgram(in.parts);
    s["scenarios"] = sources;
    s["claims"] = toJson(claims);
    // Null without the model section (its runs were not made).
    s["model"] =
        in.parts.model_section && summary_model ? toJson(*summary_model) : nlohmann::json(nullptr);
    s["systems"] = in.parts.model_section ? systems_json : nlohmann::json(nullptr);
    // Null when the report has no robustness and tuning section.
    s["robustness"] = in.robustness ? summary_robustness : nlohmann::json(nullptr);
    s["runs"] = runs;
    return s;
  }
};

ReportWriter::ReportWriter(ReportInput& input, fs::path dir, PartProgress progress)
    : impl_(std::make_unique<Impl>(input, std::move(dir), std::move(progress))) {}

ReportWriter::~ReportWriter() = default;

void ReportWriter::writeModelSection(ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.parts.model_section) return;
  m.progress("model", ReportStage::Plot);
  const ModelEvidence& e = m.in.model;
  const PartFigureScope figures = m.figuresOf(
      "model section",
      std::vector<std::string>{e.equivalence_case, traceKey(e.free_floating), traceKey(e.dem),
                               e.conservation_case, traceKey(e.coast)});
  EvidenceSummary summary;
  m.model = modelSection(m.in.model, thread.fonts, m.dir, m.in.parts.figures, summary);
  m.summary_model = summary;
  letGo(m.in.model);
}

void ReportWriter::writeFuzzySection(ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.framing.paper_sections) return;
  m.progress("fuzzy", ReportStage::Plot);
  static const scenario::Scenario kDefaults;  // no case: the default fuzzy constants
  const scenario::Scenario& sc = m.in.cases.empty() ? kDefaults : m.in.cases.front().scenario;
  std::optional<std::vector<std::string>> inputs;  // the scenario's (its fuzzy constants)
  if (m.in.cache) inputs = {m.in.cache->keyOf(sc, "fuzzy constants")};
  const PartFigureScope figures = m.figuresOf("fuzzy section", inputs);
  m.fuzzy = fuzzySection(sc, thread.fonts, m.dir, m.in.parts.figures);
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

void ReportWriter::writeSystemPicture(std::size_t system, ThreadResources& thread) {
  Impl& m = *impl_;
  if (m.in.framing.reproduction || !m.in.parts.frames) return;
  const SystemEvidence& s = m.in.systems.at(system);
  m.progress(s.cases.front(), ReportStage::Render);
  m.pictures[system] = studySystemPicture(s, m.in.cases, m.dir, *thread.renderers,
                                          m.in.parts.interactive && m.in.parts.pages);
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
  const PartFigureScope figures = m.figuresOf("comparison section", m.allRunKeys());
  m.comparison = comparisonSection(m.in.cases, thread.fonts, m.dir, m.in.parts.figures);
}

void ReportWriter::writeCaseData(std::size_t c, ThreadResources& thread) {
  Impl& m = *impl_;
  std::optional<std::vector<std::string>> inputs;
  if (m.in.cache) inputs = caseRunKeys(m.in.cases.at(c), *m.in.cache);
  const PartFigureScope figures = m.figuresOf("case data", inputs);
  m.cases.at(c) = writeCaseFolder(m.in.cases[c], m.folders[c], m.dir, thread.fonts, m.progress,
                                  m.in.parts, m.in.framing);
}

void ReportWriter::writeCaseFrames(std::size_t c, ThreadResources& thread) {
  Impl& m = *impl_;
  if (!m.in.parts.frames) return;
  const ReportCase& rc = m.in.cases.at(c);
  m.progress(rc.scenario.name, ReportStage::Render);
  m.frames[c] = drawCaseFrames(rc, m.dir / m.folders[c], *thread.renderers, m.in.parts.animation,
                               m.in.parts.interactive && m.in.parts.pages, m.in.cache);
}

void ReportWriter::writeCasePage(std::size_t c) {
  Impl& m = *impl_;
  CasePageView& page = m.cases.at(c).page;
  page.frames = m.frames[c];
  if (m.in.parts.pages)
    base::writeFileAtomic(m.dir / m.folders[c] / "index.html", m.pages.renderCase(toJson(page)));
  for (scenario::ControllerRun& run : m.in.cases[c].runs) {
    run.result.trace = run.result.trace.lastRow();
    run.result.full_rate = sim::Trace();
  }
}

nlohmann::json ReportWriter::finish() {
  Impl& m = *impl_;
  std::vector<ScenarioSourceView> scenarios;
  for (const CaseDraft& d : m.cases) scenarios.push_back(d.out.scenario);
  const std::vector<ClaimRowView> claims = claimRows(m.in, m.summary_model);
  if (m.in.parts.pages && m.in.parts.interactive) writeReportScripts(m.dir);
  if (m.in.parts.pages) {
    m.progress("index", ReportStage::Write);
    base::writeFileAtomic(m.dir / "index.html",
                          m.pages.renderIndex(toJson(m.indexView(claims, scenarios))));
  }
  const nlohmann::json summary = m.summary(claims, scenarios);
  base::writeFileAtomic(m.dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace spacearm::report
