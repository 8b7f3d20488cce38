// The best fixed gains of a law for a scenario (smpid's and pid's K'_p, K'_d, alpha; ctc's w;
// the scales of fsmpid's ranges): the gain tuner on runs of the scenario, judged by a tune
// criterion (an objective and limits on its metrics).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/Scenario.h"
#include "sim/RunMetrics.h"
#include "sim/RunVerdict.h"
#include "tune/GainTuner.h"
#include "tune/TuneCriteria.h"
#include "tune/TuneSpace.h"

namespace spacearm::tune {

// What is tuned and how.
struct FixedGainTuning {
  control::ControllerKind controller = control::ControllerKind::Smpid;  // or Fsmpid, Pid, Ctc
  bool per_joint = false;  // one value of each variable per joint, not one for all
  std::string objective = "iae";
  std::vector<MetricLimit> limits;
  int evaluations = 200;       // the whole budget, global search and polish
  double polish_share = 0.25;  // of the budget, left for the local polish
  std::uint64_t seed = 1;
  // alpha's range; none: the fuzzy scheduler's alpha levels (what the paper lets alpha be).
  std::optional<std::pair<double, double>> alpha_range;
  // ctc's w range (none: the scenario's w / 10 to x 10); fsmpid's factor range (none: 0.1-10).
  std::optional<std::pair<double, double>> omega_range, scale_range;
  // The runs judged: the scenario over its first `duration` seconds (0: all of it) at this
  // integrator accuracy (0: the scenario's). A shorter or coarser run ranks the gains at less
  // cost; the tuned scenario keeps the case's own duration and accuracy.
  double duration = 0;
  double accuracy = 0;
  // And with this integrator (none: the scenario's). An implicit one (cpodes) takes far fewer
  // steps where the law's high gains make the closed loop stiff.
  std::optional<sim::IntegratorMethod> method;
  // And with trace rows this far apart (0: the scenario's). The metrics are made from every step
  // and these rows, so coarser rows cost less and move them little.
  double output_interval = 0;
  double max_wall = 600;  // per run, s
  // Run the centre, own and tuned points again after the search for their metrics.
  bool rerun_points = true;
};

// What a point is judged by: the objective and the limits, each with the joints it counts.
struct TuneCriteria {
  std::string objective;
  std::vector<bool> objective_joints;
  std::vector<MetricLimit> limits;
  std::vector<std::vector<bool>> limit_joints;
};

struct FixedGainOutcome {
  scenario::Scenario judged;  // the scenario the runs simulate (duration, accuracy applied)
  TuneCriteria criteria;
  std::vector<TuneVariable> variables;  // what a point's values are
  TuneResult search;                    // its x in values (not logarithms)
  std::vector<double> centre, own;      // the box's centre and the scenario's own gains
  // Their runs' metrics on `judged` (none: the run failed); own's only when it is not the centre.
  std::optional<sim::RunMetrics> centre_metrics, own_metrics, tuned_metrics;
  // Their runs' verdicts (docs/metrics.md): whether the tuned gains settle at all.
  std::optional<sim::RunVerdict> centre_verdict, own_verdict, tuned_verdict;
  scenario::Scenario tuned;  // the scenario as given (own duration and accuracy), tuned gains
};

// The kind named `name` when tune takes it; else throws std::invalid_argument naming
// --controller.
control::ControllerKind tunableController(const std::string& name);

// The fixed-gain parameters smpid or pid runs with in `sc`.
control::FixedGainParameters& lawGains(scenario::Scenario& sc, control::ControllerKind controller);
const control::FixedGainParameters& lawGains(const scenario::Scenario& sc,
                                             control::ControllerKind controller);

// What the tuning searches, from its settings.
TuneSpaceSettings spaceOf(const FixedGainTuning& t);

// Checks everything before the first run: throws std::invalid_argument naming the option
// (--controller, --objective, --limit) for a controller without fixed gains, an open-loop
// scenario, a metric that is not tunable or that the scenario defines nowhere.
TuneCriteria checkedCriteria(const scenario::Scenario& sc, const FixedGainTuning& t);

// The search, then the centre, own and tuned points run again for their metrics. `progress`
// (when given) is called before each evaluation with its number. Same inputs, same outcome.
FixedGainOutcome tuneFixedGains(const scenario::Scenario& sc, const FixedGainTuning& t,
                                const std::function<void(int)>& progress = {});

// The scenario as given with the law's constants at point `x` (in values, every variable): the
// outcome's `tuned` for the search's x.
scenario::Scenario tunedScenario(const scenario::Scenario& sc, const FixedGainTuning& t,
                                 const std::vector<double>& x);

}  // namespace spacearm::tune
