// The trace checks of the run figures: which joints a trace has and which columns a figure lacks.
#include <algorithm>
#include <stdexcept>

#include "report/figures/FigureParts.h"
#include "report/figures/RunFigureTable.h"

namespace spacearm::report {

namespace {

std::vector<std::string> requiredColumns(const RunFigureRow& row, const std::vector<int>& joints) {
  std::vector<std::string> c = row.needs.columns;
  for (int j : joints)
    for (const auto& s : row.needs.joint_stems) c.push_back(jointColumn(s, j));
  return c;
}

// The joints "q2", "q3", ... of the trace, none if there is no "q2".
std::vector<int> jointsOf(const sim::Trace& trace) {
  std::vector<int> joints;
  for (int k = 2; trace.indexOf(jointColumn("q", k)) >= 0; ++k) joints.push_back(k);
  return joints;
}

}  // namespace

std::vector<int> requireColumns(RunFigure which, const sim::Trace& trace) {
  const std::vector<std::string> missing = missingColumns(which, trace);
  if (!missing.empty())
    throw std::invalid_argument(runFigureRow(which).label + ": the trace has no column '" +
                                missing.front() + "'");
  return jointsOf(trace);
}

std::vector<int> traceJoints(const sim::Trace& trace) {
  std::vector<int> joints = jointsOf(trace);
  if (joints.empty()) throw std::invalid_argument("the trace has no column 'q2' (no active joint)");
  return joints;
}

std::vector<std::string> missingColumns(RunFigure which, const sim::Trace& trace) {
  const RunFigureRow& row = runFigureRow(which);
  const std::vector<int> joints = jointsOf(trace);
  std::vector<std::string> out;
  // Without joints the joint columns cannot be listed: "q2" stands for them.
  if (joints.empty() && !row.needs.joint_stems.empty()) out.push_back("q2");
  for (const auto& c : requiredColumns(row, joints))
    if (trace.indexOf(c) < 0) out.push_back(c);
  const auto& any = row.needs.any_of;
  if (!any.empty() && std::none_of(any.begin(), any.end(),
                                   [&](const std::string& c) { return trace.indexOf(c) >= 0; }))
    out.push_back(any.front());
  return out;
}

bool hasFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (runFigureRow(which).needs_onset && !info.disturbance_onset) return false;
  return missingColumns(which, trace).empty();
}

}  // namespace spacearm::report
