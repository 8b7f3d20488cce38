// Whether fsmpid beats the same law with fixed gains, per metric of a case: against the centre
// gains (the paper's smpid baseline) and against the best fixed gains the tuner found.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/RunMetrics.h"

namespace spacearm::study {

// A metric of the comparison: a catalogue key, summed over the joints (IAE) or taken at the
// worst joint (the other per-joint ones). Lower is better for every one.
struct ComparedMetric {
  const char* key;
  const char* name;
  const char* unit;
  bool sum_of_joints;
};

// IAE, overshoot, settling time, peak torque, effort, chattering, recovery time.
const std::vector<ComparedMetric>& comparedMetrics();

// The run's number for `m`: none when the run does not define it (no disturbance to recover
// from); infinity for a settling that never comes.
std::optional<double> comparedValue(const sim::RunMetrics& run, const ComparedMetric& m);

// fsmpid beats x when it is lower by more than this share of x: the metrics agree with a run at
// accuracy 1e-12 to about 1e-4 relative (chattering to 1e-2), so smaller gaps are not evidence.
inline constexpr double kBeatMargin = 1e-3;
inline constexpr double kChatteringBeatMargin = 2e-2;

enum class Beats { Both, CentreOnly, TunedOnly, Neither };
std::string toString(Beats b);  // "both", "the centre gains only", ...

struct MetricComparison {
  std::string case_name;
  ComparedMetric metric;
  double fsmpid = 0, centre = 0, tuned = 0;
  Beats beats = Beats::Neither;
};

// Whether a beats b by the metric's margin (a finite settling beats never).
bool beatsBy(double a, double b, const ComparedMetric& m);

// Every metric the three runs all define, in comparedMetrics' order.
std::vector<MetricComparison> compareGains(const std::string& case_name,
                                           const sim::RunMetrics& fsmpid,
                                           const sim::RunMetrics& centre,
                                           const sim::RunMetrics& tuned);

}  // namespace spacearm::study
