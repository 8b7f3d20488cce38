// The per-metric verdicts of fsmpid against fixed gains.
#include "study/GainComparison.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/MetricCatalog.h"

namespace spacearm::study {

const std::vector<ComparedMetric>& comparedMetrics() {
  static const std::vector<ComparedMetric> metrics = {
      {"iae", "IAE (sum of the joints)", "rad s", true},
      {"overshoot_pct", "overshoot (worst joint)", "%", false},
      {"settling_time_s", "settling time (worst joint)", "s", false},
      {"peak_torque", "peak torque (worst joint)", "N m", false},
      {"effort", "effort", "N\u00b2 m\u00b2 s", false},
      {"chattering", "chattering", "N m", false},
      {"recovery_time_s", "recovery time", "s", false}};
  return metrics;
}

std::optional<double> comparedValue(const sim::RunMetrics& run, const ComparedMetric& m) {
  const sim::MetricEntry* e = sim::findMetric(m.key);
  if (!e) return std::nullopt;
  if (!e->per_joint) return sim::runMetricValue(run, m.key);
  std::optional<double> out;
  for (const auto& j : run.joints) {
    const std::optional<double> v = sim::jointMetricValue(j, m.key);
    // A per-joint metric some joint lacks (no edge there) is taken over the others; a joint
    // with an edge that never settles counts as settling never (infinity).
    if (!v) {
      if (std::strcmp(m.key, "settling_time_s") == 0 && j.overshoot_pct) return INFINITY;
      continue;
    }
    out = !out ? *v : (m.sum_of_joints ? *out + *v : std::max(*out, *v));
  }
  return out;
}

std::string toString(Beats b) {
  switch (b) {
    case Beats::Both:
      return "both";
    case Beats::CentreOnly:
      return "the centre gains only";
    case Beats::TunedOnly:
      return "the tuned gains only";
    case Beats::Neither:
      return "neither";
  }
  return "?";
}

bool beatsBy(double a, double b, const ComparedMetric& m) {
  const double margin = std::strcmp(m.key, "chattering") == 0 ? kChatteringBeatMargin : kBeatMargin;
  if (std::isinf(b)) return std::isfinite(a);  // settles, against never
  return a < b - margin * std::abs(b);
}

std::vector<MetricComparison> compareGains(const std::string& case_name,
                                           const sim::RunMetrics& fsmpid,
                                           const sim::RunMetrics& centre,
                                           const sim::RunMetrics& tuned) {
  std::vector<MetricComparison> out;
  for (const ComparedMetric& m : comparedMetrics()) {
    const auto f = comparedValue(fsmpid, m), c = comparedValue(centre, m),
               t = comparedValue(tuned, m);
    if (!f || !c || !t) continue;
    const bool over_centre = beatsBy(*f, *c, m), over_tuned = beatsBy(*f, *t, m);
    out.push_back({case_name, m, *f, *c, *t,
                   over_centre && over_tuned ? Beats::Both
                   : over_centre             ? Beats::CentreOnly
                   : over_tuned              ? Beats::TunedOnly
                                             : Beats::Neither});
  }
  return out;
}

}  // namespace spacearm::study
