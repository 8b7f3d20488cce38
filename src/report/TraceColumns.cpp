// The map of trace.csv's per-joint columns to the joints' names (TraceColumns.h).
#include "report/TraceColumns.h"

#include <cctype>

#include "base/FormatVersion.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"

namespace spacearm::report {

bool hasJointNames(const model::ManipulatorParameters& p) {
  for (int k = 0; k < p.armLinkCount(); ++k)
    if (!model::jointName(p, k).empty()) return true;
  return false;
}

nlohmann::json traceColumnsJson(const std::vector<std::string>& columns,
                                const model::ManipulatorParameters& p) {
  nlohmann::json joints = nlohmann::json::array();
  for (int k = 0; k < p.armLinkCount(); ++k) {
    const std::string number = model::jointLabel(k);
    nlohmann::json mine = nlohmann::json::array();
    for (const std::string& c : columns) {
      const std::size_t stem = c.size() - std::min(c.size(), number.size());
      if (stem > 0 && c.compare(stem, std::string::npos, number) == 0 &&
          std::isalpha(static_cast<unsigned char>(c[stem - 1])))
        mine.push_back(c);
    }
    joints.push_back(
        {{"number", model::jointNumber(k)}, {"name", model::jointName(p, k)}, {"columns", mine}});
  }
  return {{"format_version", base::kFormatVersion}, {"robot", p.name}, {"joints", joints}};
}

}  // namespace spacearm::report
