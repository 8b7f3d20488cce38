// `spacearm dem`: Table 4 and the DEM computed from it by Eq. (11), beside the printed Table 5.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/ScenarioSource.h"
#include "model/DemParameters.h"

namespace spacearm::cli {

namespace {

// The paper's tables hold lengths along the link; a vector off the body x axis prints its norm.
double length(const Eigen::Vector3d& v) {
  return v.y() == 0 && v.z() == 0 ? v.x() : v.norm();
}
bool isotropic(const Eigen::Matrix3d& I) {
  return (I - I(2, 2) * Eigen::Matrix3d::Identity()).norm() == 0;
}

nlohmann::json vectorJson(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

int printJson(const model::DemParameters& dem) {
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : dem.links) {
    nlohmann::json inertia = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      inertia.push_back({l.inertia(r, 0), l.inertia(r, 1), l.inertia(r, 2)});
    links.push_back({{"W", length(l.W)},
                     {"lc", length(l.lc)},
                     {"m", l.mass},
                     {"I", l.inertia(2, 2)},
                     {"W_vector", vectorJson(l.W)},
                     {"lc_vector", vectorJson(l.lc)},
                     {"I_tensor", inertia}});
  }
  nlohmann::json out = {{"links", links}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

int printTables(const scenario::Scenario& sc, const model::DemParameters& dem) {
  const auto& p = sc.system;
  std::printf("System: %s (%s)\n\n", sc.name.c_str(), sc.source.c_str());
  std::printf("Table 4: the free-floating manipulator\n");
  std::printf("  %-6s %10s %10s %10s %12s\n", "link", "L_i (m)", "R_i (m)", "m_i (kg)",
              "I_i (kg m2)");
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const auto& b = p.bodies[i];
    char L[32] = "-";
    if (i > 0) std::snprintf(L, sizeof L, "%.4f", length(b.L));
    std::printf("  %-6s %10s %10.4f %10.4f %12.4f%s\n",
                i == 0 ? "base" : std::to_string(i + 1).c_str(), L, length(b.R), b.mass,
                b.inertia(2, 2), isotropic(b.inertia) ? "" : " (Izz)");
  }
  const bool table4 = sc.source == "built-in Table 4" || [&] {
    const auto t4 = model::table4();
    if (t4.bodies.size() != p.bodies.size()) return false;
    for (std::size_t i = 0; i < p.bodies.size(); ++i)
      if (t4.bodies[i].mass != p.bodies[i].mass || t4.bodies[i].L != p.bodies[i].L ||
          t4.bodies[i].R != p.bodies[i].R || t4.bodies[i].inertia != p.bodies[i].inertia ||
          (i > 0 && t4.joint_axes[i - 1] != p.joint_axes[i - 1]))
        return false;
    return true;
  }();
  const auto printed = model::printedTable5();
  std::printf("\nTable 5: the DEM by Eq. (11)%s\n",
              table4 ? ", beside the paper's printed values" : "");
  std::printf("  %-6s %12s %12s %12s %12s", "link", "W_i (m)", "l_ci (m)", "m'_i (kg)",
              "I'_i (kg m2)");
  if (table4) std::printf("   | printed: %6s %6s %6s %6s", "W", "l_c", "m", "I");
  std::printf("\n");
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const auto& l = dem.links[i];
    std::printf("  %-6zu %12.9f %12.9f %12.9f %12.9f", i + 1, length(l.W), length(l.lc), l.mass,
                l.inertia(2, 2));
    if (table4)
      std::printf("   | %15.3f %6.3f %6.3g %6.3g", printed[i].W, printed[i].lc, printed[i].m,
                  printed[i].I);
    std::printf("\n");
  }
  std::printf("\nm'_1 has no effect: that link's centre of mass sits on the fixed pivot C0.\n");
  return 0;
}

}  // namespace

Action addDemCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("dem", "Print Table 4 and the DEM of Eq. (11) (Table 5)");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("scenario", *file, "Scenario file whose [system] to map (default: Table 4)");
  cmd->add_flag("--json", *json, "Print {\"links\": [{\"W\", \"lc\", \"m\", \"I\"}, ...]}");
  addQuietOption(*cmd);
  return [file, json] {
    const scenario::Scenario sc = resolveScenario(*file, "");
    const model::DemParameters dem = model::mapToDem(sc.system);
    return *json ? printJson(dem) : printTables(sc, dem);
  };
}

}  // namespace spacearm::cli
