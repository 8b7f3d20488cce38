// The sections that check the model: the paper's system (Tables 4 and 5) and every other system.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "graphics/plot/Fonts.h"
#include "report/ReportInput.h"
#include "report/pages/SectionViews.h"

namespace spacearm::report {

// The systems of `cases` other than the paper's, in order of first use, with the cases that
// simulate each (their evidence left empty).
std::vector<SystemEvidence> otherSystems(const std::vector<ReportCase>& cases);

// What the verification runs measured (over the traces' common rows).
struct EvidenceMeasures {
  double max_dq = 0;                    // rad: largest |q_i(free-floating) - q_i(DEM)|
  double max_dee = 0;                   // m: largest end-effector distance between the two
  double com_drift = 0;                 // m: largest distance of C0 from the origin while coasting
  double momentum_change_relative = 0;  // max |L(t) - L(0)| / |L(0)| while coasting
  double energy_change_relative = 0;    // max |T(t) - T(0)| / T(0) while coasting
  double equivalence_seconds = 0, conservation_seconds = 0;  // the runs' spans
};

EvidenceMeasures measureEvidence(const ModelEvidence& m, int arm_links);

// The checks of a system, named by their cases, and what they measured.
struct EvidenceSummary {
  std::string equivalence_case, conservation_case;
  EvidenceMeasures measures;
};
// A system other than the paper's: its checks, its cases and its active joints.
struct SystemSummary {
  EvidenceSummary evidence;
  std::vector<std::string> cases;
  int arm_links = 0;
};
// summary.json's "model" and each of its "systems".
nlohmann::json toJson(const EvidenceSummary& s);
nlohmann::json toJson(const SystemSummary& s);

// The model section: Table 4, Table 5 beside the printed one, and the measured figures; fills
// summary_model with the measures.
// Without figures, a note says so in their place.
ModelSectionView modelSection(const ModelEvidence& m, const graphics::plot::Fonts& fonts,
                              const std::filesystem::path& dir, bool with_figures,
                              EvidenceSummary& summary_model);

// One system of the "Beyond the paper" section: its bodies, its DEM by Eq. (11), the same two
// checks as the paper's system (figures under dir/systems/), links to its cases; fills
// summary_system with the measures. Case pages are at CASE/index.html.
SystemSectionView systemSection(const SystemEvidence& s, const graphics::plot::Fonts& fonts,
                                const std::filesystem::path& dir, bool with_figures,
                                SystemSummary& summary_system);

}  // namespace spacearm::report
