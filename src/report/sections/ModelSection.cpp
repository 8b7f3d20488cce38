// The model's checks as page sections: tables of the system and its DEM, and what the
// verification runs measured on it.
#include "report/sections/ModelSection.h"

#include <algorithm>
#include <cmath>

#include "model/DemParameters.h"
#include "model/JointNumbering.h"
#include "report/figures/ModelFigures.h"
#include "report/sections/ScenarioSection.h"
#include "report/sections/SectionParts.h"

namespace spacearm::report {

namespace fs = std::filesystem;

namespace {

double maxAbsDifference(const sim::Trace& a, const sim::Trace& b,
                        const std::vector<std::string>& columns) {
  double d = 0;
  for (const auto& c : columns)
    for (std::size_t i = 0; i < std::min(a.rowCount(), b.rowCount()); ++i)
      d = std::max(d, std::abs(a.column(c)[i] - b.column(c)[i]));
  return d;
}

double span(const sim::Trace& t) {
  return t.rowCount() > 1 ? t.column("t").back() - t.column("t").front() : 0;
}

EvidenceSummary summaryOf(const ModelEvidence& m, const EvidenceMeasures& e) {
  return {m.equivalence_case, m.conservation_case, e};
}

// The equivalence and conservation figures with their measured captions, as dir/folder/PREFIX*.
std::vector<FigureView> evidenceFigures(const ModelEvidence& m, const EvidenceMeasures& e,
                                        const graphics::plot::Fonts& fonts, const fs::path& dir,
                                        const std::string& folder, const std::string& prefix) {
  std::vector<FigureView> figures;
  figures.push_back(saveFigureView(
      equivalenceFigure(m.free_floating, m.dem, m.equivalence_case), fonts, dir, folder,
      prefix + "equivalence",
      "Same torques, same initial state: the free-floating system and its DEM, each integrated "
      "by Simbody. Largest joint-angle difference " +
          sci(e.max_dq) + " rad, end effector " + sci(e.max_dee) + " m over " +
          fixed(e.equivalence_seconds, 0) + " s."));
  figures.push_back(saveFigureView(
      conservationFigure(m.coast, m.conservation_case, true), fonts, dir, folder,
      prefix + "conservation",
      "Torque-free free-floating plant: C0 stays within " + sci(e.com_drift) +
          " m of the origin; angular momentum changes by " + sci(e.momentum_change_relative) +
          " and kinetic energy by " + sci(e.energy_change_relative) + " (relative) over " +
          fixed(e.conservation_seconds, 0) + " s."));
  return figures;
}

}  // namespace

std::vector<SystemEvidence> otherSystems(const std::vector<ReportCase>& cases) {
  const model::ManipulatorParameters paper = model::table4();
  std::vector<SystemEvidence> systems;
  for (const ReportCase& rc : cases) {
    const model::ManipulatorParameters& p = rc.scenario.system;
    if (model::sameSystem(p, paper)) continue;
    auto it = std::find_if(systems.begin(), systems.end(),
                           [&](const auto& s) { return model::sameSystem(s.system, p); });
    if (it == systems.end())
      systems.push_back({p, {rc.scenario.name}, {}});
    else
      it->cases.push_back(rc.scenario.name);
  }
  return systems;
}

EvidenceMeasures measureEvidence(const ModelEvidence& m, int arm_links) {
  EvidenceMeasures e;
  std::vector<std::string> q_cols, ee_cols{"ee_x", "ee_y", "ee_z"};
  for (int k = 0; k < arm_links; ++k) q_cols.push_back("q" + model::jointLabel(k));
  e.max_dq = maxAbsDifference(m.free_floating, m.dem, q_cols);
  e.max_dee = maxAbsDifference(m.free_floating, m.dem, ee_cols);
  e.equivalence_seconds = std::min(span(m.free_floating), span(m.dem));
  const sim::Trace& c = m.coast;
  e.conservation_seconds = span(c);
  if (c.rowCount() == 0) return e;
  double dL = 0, dT = 0;
  for (std::size_t i = 0; i < c.rowCount(); ++i) {
    e.com_drift = std::max(
        e.com_drift, std::hypot(c.column("com_x")[i], c.column("com_y")[i], c.column("com_z")[i]));
    dL = std::max(dL, std::hypot(c.column("L_x")[i] - c.column("L_x")[0],
                                 c.column("L_y")[i] - c.column("L_y")[0],
                                 c.column("L_z")[i] - c.column("L_z")[0]));
    dT = std::max(dT, std::abs(c.column("ke")[i] - c.column("ke")[0]));
  }
  e.momentum_change_relative =
      dL / std::hypot(c.column("L_x")[0], c.column("L_y")[0], c.column("L_z")[0]);
  e.energy_change_relative = dT / c.column("ke")[0];
  return e;
}

nlohmann::json toJson(const EvidenceSummary& s) {
  const EvidenceMeasures& e = s.measures;
  return {{"equivalence_case", s.equivalence_case},
          {"equivalence_max_dq", e.max_dq},
          {"equivalence_max_dee", e.max_dee},
          {"conservation_case", s.conservation_case},
          {"com_drift_max", e.com_drift},
          {"momentum_change_relative", e.momentum_change_relative},
          {"energy_change_relative", e.energy_change_relative}};
}

nlohmann::json toJson(const SystemSummary& s) {
  nlohmann::json j = toJson(s.evidence);
  j["cases"] = s.cases;
  j["arm_links"] = s.arm_links;
  return j;
}

ModelSectionView modelSection(const ModelEvidence& m, const graphics::plot::Fonts& fonts,
                              const fs::path& dir, bool with_figures,
                              EvidenceSummary& summary_model) {
  const model::ManipulatorParameters p = model::table4();
  const model::DemParameters dem = model::mapToDem(p);
  ModelSectionView v;
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const auto& b = p.bodies[i];
    v.table4.push_back({i == 0 ? std::string("base") : std::to_string(i + 1),
                        i == 0 ? std::string("—") : fixed(b.L.x(), 3), fixed(b.R.x(), 3),
                        fixed(b.mass, 3), fixed(b.inertia(2, 2), 3)});
  }
  const auto printed = model::printedTable5();
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const auto& l = dem.links[i];
    v.table5.push_back({std::to_string(i + 1), fixed(l.W.x(), 6), fixed(l.lc.x(), 6),
                        fixed(l.mass, 6), fixed(l.inertia(2, 2), 6), fixed(printed[i].W, 3),
                        fixed(printed[i].lc, 3), fixed(printed[i].m, 1), fixed(printed[i].I, 1)});
  }
  const EvidenceMeasures e = measureEvidence(m, p.armLinkCount());
  summary_model = summaryOf(m, e);
  v.notes = {"Eq. (11) in the form of Liang, Xu and Bergerman (1998); exact values are used.",
             "m'_1 has no effect: link 1's centre of mass sits on the pivot C0."};
  if (with_figures)
    v.figures = evidenceFigures(m, e, fonts, dir, "model", "");
  else
    v.notes.push_back(kNoFiguresHere);
  return v;
}

SystemSectionView systemSection(const SystemEvidence& s, const graphics::plot::Fonts& fonts,
                                const fs::path& dir, bool with_figures,
                                SystemSummary& summary_system) {
  const int n = s.system.armLinkCount();
  const EvidenceMeasures e = measureEvidence(s.evidence, n);
  summary_system = {summaryOf(s.evidence, e), s.cases, n};
  SystemSectionView v;
  for (std::size_t i = 0; i < s.cases.size(); ++i)
    v.cases.push_back({s.cases[i], s.cases[i] + "/index.html", i + 1 == s.cases.size()});
  const std::string joints = std::to_string(n) + " active joint" + (n == 1 ? "" : "s");
  v.name = "The system of " + s.cases.front() +
           (s.system.name.empty() ? "" : ": robot " + s.system.name) + " (" + joints + ")";
  v.tables = {bodiesTable("Bodies", s.system), demTable("DEM, computed by Eq. (11)", s.system)};
  // The first case names the figures: case names are distinct and safe file names.
  if (with_figures)
    v.figures = evidenceFigures(s.evidence, e, fonts, dir, "systems", s.cases.front() + "-");
  else
    v.notes = {kNoFiguresHere};
  return v;
}

}  // namespace spacearm::report
