// Shared by the sim tests: run a scenario on a given plant, and compare traces.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "scenario/ScenarioLoader.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::sim::testing {

inline scenario::Scenario scenarioFile(const std::string& name) {
  return scenario::loadScenarioFile(std::string(SPACEARM_SOURCE_DIR) + "/assets/scenarios/" + name +
                                    ".toml");
}

inline double maxAbsDifference(const Trace& a, const Trace& b, const std::string& column) {
  const auto &x = a.column(column), &y = b.column(column);
  double d = 0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    d = std::max(d, std::abs(x[i] - y[i]));
  return d;
}

inline double maxAbs(const Trace& a, const std::string& column) {
  double d = 0;
  for (double x : a.column(column)) d = std::max(d, std::abs(x));
  return d;
}

}  // namespace spacearm::sim::testing
