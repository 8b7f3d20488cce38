// The objective and limits of a gain tuning, from the metric catalogue's keys.
#include "tune/TuneCriteria.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/JoinedText.h"
#include "scenario/ScenarioRun.h"
#include "sim/MetricCatalog.h"
#include "sim/Trace.h"

namespace spacearm::tune {

namespace {

bool perJoint(const std::string& key) {
  const sim::MetricEntry* e = sim::findMetric(key);
  return e && e->per_joint;
}

std::string keyList() {
  return base::joined(tunableMetrics(), ", ");
}

}  // namespace

const std::vector<std::string>& tunableMetrics() {
  // The joint-space catalogues' keys but the signed final base rotation and the Lyapunov
  // diagnostics. The tracking and limit metrics are null in runs without a moving reference or
  // limits; the task metrics are gjm-rmrc's, a law tune has no constants of.
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const auto* catalog :
         {&sim::metricCatalog(), &sim::trackingMetricCatalog(), &sim::limitMetricCatalog()})
      for (const auto& e : *catalog) {
        const std::string key = e.key;
        if (key != "base_rotation_final" && key != "dV_rising_share" && key != "dVM_rising_share")
          out.push_back(key);
      }
    return out;
  }();
  return keys;
}

void checkTunableMetric(const std::string& key, const std::string& option) {
  const auto& keys = tunableMetrics();
  if (std::find(keys.begin(), keys.end(), key) != keys.end()) return;
  const std::string why = sim::findMetric(key)
                              ? "is a metric tune does not take (not a cost to lower)"
                              : "is not a metric (spacearm list metrics)";
  throw std::invalid_argument(option + ": '" + key + "' " + why + "; tune takes " + keyList());
}

MetricLimit parseLimit(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("--limit '" + text + "': " + why +
                                " (expected KEY<=X or KEY>=X, e.g. peak_torque<=10)");
  };
  std::size_t at = text.find("<=");
  const bool at_most = at != std::string::npos;
  if (!at_most) at = text.find(">=");
  if (at == std::string::npos) fail("no <= or >=");
  MetricLimit l;
  l.key = text.substr(0, at);
  l.at_most = at_most;
  if (l.key.empty()) fail("no metric before the comparison");
  const std::string number = text.substr(at + 2);
  std::size_t used = 0;
  try {
    l.bound = std::stod(number, &used);
  } catch (...) {
    used = 0;
  }
  if (number.empty() || used != number.size() || !std::isfinite(l.bound))
    fail("'" + number + "' is not a finite number");
  checkTunableMetric(l.key, "--limit '" + text + "'");
  return l;
}

std::string MetricLimit::text() const {
  return key + (at_most ? "<=" : ">=") + sim::formatNumber(bound);
}

std::vector<bool> countedJoints(const scenario::Scenario& sc, const std::string& key,
                                const std::string& option) {
  const int n = sc.system.armLinkCount();
  std::vector<bool> counted(static_cast<std::size_t>(n), true);
  const std::optional<double> onset = scenario::disturbanceOnset(sc);
  if ((key == "disturbance_peak" || key == "recovery_time_s") && !onset)
    throw std::invalid_argument(option + ": " + key + " needs a disturbance, and " + sc.source +
                                " has none");
  if (key == "saturated_share" || key == "lower_excess" || key == "upper_excess" ||
      key == "velocity_excess") {
    // The joints that have the limit the metric measures against.
    const std::vector<model::JointLimits> limits = scenario::jointLimits(sc);
    bool any = false;
    for (int k = 0; k < n; ++k) {
      const std::size_t j = static_cast<std::size_t>(k);
      const model::JointLimits l = j < limits.size() ? limits[j] : model::JointLimits{};
      counted[j] = key == "saturated_share" ? l.effort.has_value()
                   : key == "lower_excess"  ? l.lower.has_value()
                   : key == "upper_excess"  ? l.upper.has_value()
                                            : l.velocity.has_value();
      any = any || counted[j];
    }
    if (!any)
      throw std::invalid_argument(option + ": " + key + " needs a joint with that limit, and " +
                                  sc.source + " has none");
    return counted;
  }
  if (key == "tracking_error_max" || key == "tracking_error_rms") {
    // The joints whose reference moves (a motion of some duration: quintic, trapezoid, spline).
    bool any = false;
    for (int k = 0; k < n; ++k) {
      bool moves = false;
      if (static_cast<std::size_t>(k) < sc.references.size())
        for (const auto& m : sc.references[static_cast<std::size_t>(k)].motions())
          moves = moves || m.duration > 0;
      counted[static_cast<std::size_t>(k)] = moves;
      any = any || moves;
    }
    if (!any)
      throw std::invalid_argument(option + ": " + key +
                                  " needs a moving reference (a quintic, trapezoid or spline), " +
                                  "and " + sc.source + " has none");
    return counted;
  }
  if (key != "overshoot_pct" && key != "settling_time_s") return counted;
  const double edge_end = onset ? *onset : sc.run.duration;
  bool any = false;
  for (int k = 0; k < n; ++k) {
    bool edge = false;
    if (static_cast<std::size_t>(k) < sc.references.size())
      for (const auto& e : sc.references[static_cast<std::size_t>(k)].motions())
        edge = edge || e.time < edge_end;
    counted[static_cast<std::size_t>(k)] = edge;
    any = any || edge;
  }
  if (!any)
    throw std::invalid_argument(option + ": " + key +
                                " needs a reference edge or motion (a step, " +
                                "pulse, piecewise, quintic, trapezoid or spline reference) " +
                                "before any disturbance, and " + sc.source + " has none");
  return counted;
}

std::optional<double> objectiveValue(const sim::RunMetrics& m, const std::string& key,
                                     const std::vector<bool>& counted) {
  if (!perJoint(key)) return sim::runMetricValue(m, key);
  double sum = 0;
  for (std::size_t k = 0; k < m.joints.size(); ++k) {
    if (k < counted.size() && !counted[k]) continue;
    const std::optional<double> v = sim::jointMetricValue(m.joints[k], key);
    if (!v) return std::nullopt;
    sum += *v;
  }
  return sum;
}

std::optional<double> limitedValue(const sim::RunMetrics& m, const MetricLimit& limit,
                                   const std::vector<bool>& counted) {
  if (!perJoint(limit.key)) return sim::runMetricValue(m, limit.key);
  std::optional<double> worst;
  for (std::size_t k = 0; k < m.joints.size(); ++k) {
    if (k < counted.size() && !counted[k]) continue;
    const std::optional<double> v = sim::jointMetricValue(m.joints[k], limit.key);
    if (!v) return std::nullopt;
    if (!worst || (limit.at_most ? *v > *worst : *v < *worst)) worst = v;
  }
  return worst;
}

double limitExcess(double value, const MetricLimit& limit) {
  return limit.at_most ? value - limit.bound : limit.bound - value;
}

}  // namespace spacearm::tune
