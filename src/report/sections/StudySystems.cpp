// The study's title and its systems: names, sources, mass properties and the reused checks.
#include "report/sections/StudySystems.h"

#include <algorithm>
#include <cstdio>

#include "base/JoinedText.h"
#include "base/SignificantDigits.h"
#include "report/sections/ScenarioSection.h"
#include "report/sections/SectionParts.h"

namespace spacearm::report {

namespace {

// What the index says of a system whose checks were not made.
const char* kNoChecks =
    "Not checked: this report was written without the model section (spacearm report "
    "--no-model-section), so the DEM-equivalence and conservation runs of this system were not "
    "made.";

const ReportCase* caseNamed(const std::vector<ReportCase>& cases, const std::string& name) {
  for (const ReportCase& c : cases)
    if (c.scenario.name == name) return &c;
  return nullptr;
}

// Where a case's arm was read from, in words.
std::string sourceOf(const scenario::Scenario& sc) {
  if (!sc.urdf) return "the [[system.body]] tables of " + sc.source;
  const std::string robot = urdfRobotName(sc.urdf->text);
  return (robot.empty() ? std::string("the URDF ") : "the URDF robot " + robot + ", ") +
         sc.urdf->source;
}

// The system's label: its URDF robot name when it has one.
std::string labelOf(const scenario::Scenario& sc) {
  return sc.urdf ? urdfRobotName(sc.urdf->text) : std::string();
}

std::string number(double x) {
  return base::significantDigits(x, 6);
}

std::string vec3(const Eigen::Vector3d& v) {
  const double tiny = 1e-12 * std::max(1.0, v.cwiseAbs().maxCoeff());
  auto n = [&](double x) { return number(std::abs(x) <= tiny ? 0.0 : x); };
  return "(" + n(v.x()) + ", " + n(v.y()) + ", " + n(v.z()) + ")";
}

}  // namespace

std::string urdfRobotName(const std::string& text) {
  const std::size_t robot = text.find("<robot");
  if (robot == std::string::npos) return "";
  const std::size_t end = text.find('>', robot);
  const std::size_t name = text.find("name=", robot);
  if (name == std::string::npos || (end != std::string::npos && name > end)) return "";
  const std::size_t open = name + 5;
  if (open >= text.size() || (text[open] != '"' && text[open] != '\'')) return "";
  const std::size_t close = text.find(text[open], open + 1);
  return close == std::string::npos ? "" : text.substr(open + 1, close - open - 1);
}

std::string studyTitle(const std::vector<ReportCase>& cases) {
  for (const ReportCase& c : cases)
    if (c.scenario.report.title) return *c.scenario.report.title;
  // The systems in order of first use, each with its cases.
  std::vector<std::pair<const ReportCase*, std::vector<std::string>>> groups;
  for (const ReportCase& c : cases) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) {
      return model::sameSystem(g.first->scenario.system, c.scenario.system) &&
             labelOf(g.first->scenario) == labelOf(c.scenario);
    });
    if (it == groups.end())
      groups.push_back({&c, {c.scenario.name}});
    else
      it->second.push_back(c.scenario.name);
  }
  return base::joined(groups, "; ", [](const auto& g) {
    const std::string label = labelOf(g.first->scenario);
    return (label.empty() ? std::string() : label + ": ") + base::joined(g.second, ", ");
  });
}

TableView massPropertiesTable(const model::ManipulatorParameters& p) {
  // Centres of mass at zero joint angles: C_1 at the origin, J_{k+1} = C_k + R_k, C_{k+1} =
  // J_{k+1} + L_{k+1}.
  std::vector<Eigen::Vector3d> c(p.bodies.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 1; k < p.bodies.size(); ++k)
    c[k] = c[k - 1] + p.bodies[k - 1].R + p.bodies[k].L;
  const double mass = p.totalMass();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < p.bodies.size(); ++k) com += p.bodies[k].mass * c[k];
  com /= mass;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < p.bodies.size(); ++k) {
    const Eigen::Vector3d r = c[k] - com;
    inertia +=
        p.bodies[k].inertia +
        p.bodies[k].mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const double big = inertia.cwiseAbs().maxCoeff();
  auto e = [&](double x) { return number(std::abs(x) <= 1e-12 * big ? 0.0 : x); };
  const std::string tensor = "(" + e(inertia(0, 0)) + ", " + e(inertia(1, 1)) + ", " +
                             e(inertia(2, 2)) + ", " + e(inertia(0, 1)) + ", " + e(inertia(0, 2)) +
                             ", " + e(inertia(1, 2)) + ")";
  return {"The whole system at zero joint angles",
          {"Quantity", "Value", "Unit"},
          {{{"total mass", number(mass), "kg"}, std::nullopt},
           {{"centre of mass, from the base's", vec3(com), "m"}, std::nullopt},
           {{"inertia about it: xx, yy, zz, xy, xz, yz", tensor, "kg m\u00b2"}, std::nullopt},
           {{"bodies (base and arm links)", std::to_string(p.bodies.size()), ""}, std::nullopt}}};
}

SystemSectionView studySystemSection(const SystemEvidence& s, const std::vector<ReportCase>& cases,
                                     const SystemSectionView* checked) {
  SystemSectionView v;
  if (checked) {
    v = *checked;
  } else {
    for (std::size_t i = 0; i < s.cases.size(); ++i)
      v.cases.push_back({s.cases[i], s.cases[i] + "/index.html", i + 1 == s.cases.size()});
    v.tables = {bodiesTable("Bodies", s.system), demTable("DEM, computed by Eq. (11)", s.system)};
    v.notes = {kNoChecks};
  }
  std::string label;
  for (const std::string& name : s.cases)
    if (const ReportCase* rc = caseNamed(cases, name)) {
      const std::string source = sourceOf(rc->scenario);
      if (std::find(v.sources.begin(), v.sources.end(), source) == v.sources.end())
        v.sources.push_back(source);
      if (label.empty()) label = labelOf(rc->scenario);
    }
  const int n = s.system.armLinkCount();
  v.name = (label.empty() ? "The system of " + s.cases.front() : label) + " (" + std::to_string(n) +
           " active joint" + (n == 1 ? "" : "s") + ")";
  v.tables.insert(v.tables.begin() + 1, massPropertiesTable(s.system));
  return v;
}

}  // namespace spacearm::report
