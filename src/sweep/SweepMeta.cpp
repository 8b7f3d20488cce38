// The meta rows of a sweep database, in the order written.
#include "sweep/SweepMeta.h"

#include "base/FormatVersion.h"
#include "base/Provenance.h"
#include "base/Sha256.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "sim/Trace.h"

namespace spacearm::sweep {

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

}  // namespace

sweep::SweepMeta sweepMeta(const scenario::Scenario& sc, const std::string& scenario_text,
                           const scenario::SweepSettings& s,
                           const std::vector<std::string>& controllers, const std::string& shard) {
  const nlohmann::json program = base::provenance();
  sweep::SweepMeta meta = {{"schema_version", std::to_string(sweep::kSweepSchemaVersion)},
                           {"format_version", std::to_string(base::kFormatVersion)},
                           {"spacearm_version", program["version"].get<std::string>()},
                           {"spacearm_commit", program["commit"].get<std::string>()},
                           {"scenario_name", sc.name},
                           {"scenario_source", sc.source},
                           {"scenario_sha256", base::sha256Hex(scenario_text)},
                           {"controllers", joined(controllers)},
                           {"runs", std::to_string(s.runs)},
                           {"spread", sim::formatNumber(s.spread)},
                           {"seed", std::to_string(s.seed)},
                           {"parameters", joined(s.parameters)},
                           {"distribution", s.distribution},
                           {"shard", shard}};
  // The columns keep the joints' numbers (iae_2, ...); a system with joint names says which is
  // which, "2=shoulder_pan_joint,3=...".
  std::vector<std::string> names;
  for (int k = 0; k < sc.system.armLinkCount(); ++k)
    if (!model::jointName(sc.system, k).empty())
      names.push_back(model::jointLabel(k) + "=" + model::jointName(sc.system, k));
  if (!names.empty()) meta.push_back({"joint_names", joined(names)});
  return meta;
}

}  // namespace spacearm::sweep
