// The report's robustness and tuning study, as runs: a sweep of one case over plants drawn
// around the controller's model, and the best fixed gains of each case that runs fsmpid beside
// smpid (the same law with fixed gains), tuned under fsmpid's own peak torque.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"
#include "scenario/SweepSettings.h"
#include "sweep/SweepDatabase.h"
#include "tune/FixedGainTuning.h"

namespace spacearm::study {

struct RobustnessSettings {
  // The swept case, with its [sweep] table (the sweep's defaults without one).
  scenario::Scenario sweep_case;
  // Each tuning's budget (runs, global search and polish) and seed.
  int tune_evaluations = 16;
  std::uint64_t tune_seed = 1;
  // The runs of a tuning are judged at this accuracy, up to `tune_tail` seconds after the case's
  // last reference edge or disturbance start (the responses to all of them, not the long rest).
  double tune_accuracy = 1e-7;
  sim::IntegratorMethod tune_method = sim::IntegratorMethod::CPodes;
  double tune_output_interval = 0.2;  // s, the judged runs' trace rows
  double tune_tail = 10;
  // Only the cases that simulate the paper's Table 4 system are tuned (the paper's claims are on
  // it); false: every case tunedCase takes.
  bool tune_paper_system_only = false;
};

// One case's tuning, and its tuned gains run on the whole case as the report runs it.
struct CaseTuning {
  std::string case_name;
  tune::FixedGainTuning tuning;            // what was asked (the limit: fsmpid's peak torque)
  double judged_duration = 0;              // s
  std::optional<tune::TuneResult> search;  // none: not tuned (see failure)
  std::vector<double> centre;              // the gain box's centre (the case's smpid gains)
  scenario::Scenario tuned;                // the case with the tuned gains, smpid only
  // The tuned gains' run of the whole case (its own duration and accuracy): its metrics.
  std::optional<sim::RunMetrics> tuned_metrics;
  std::string failure;  // why there is no tuning or no tuned run ("" when both are there)
};

struct RobustnessEvidence {
  scenario::Scenario sweep_case;
  scenario::SweepSettings sweep;
  sweep::SweepData data;  // rows by controller, then run; wall times zeroed (not reproducible)
  std::vector<CaseTuning> tunings;  // in report order
};

// The seconds a case's tuning judges: `tail` after its last reference edge (a motion's end) or
// disturbance start, within its duration.
double judgedDuration(const scenario::Scenario& sc, double tail);

// Whether a case is tuned: closed loop with both fsmpid and smpid, the controller's model exact
// (an estimate is the sweep's matter) and a reference edge or motion (the limit and the comparison
// need a response to judge).
bool tunedCase(const scenario::Scenario& sc);

// The tuning of `sc`: smpid's K'_p, K'_d and alpha minimising IAE (summed over the joints) with
// every joint's peak torque at most `fsmpid_peak` (fsmpid's largest in the same case).
tune::FixedGainTuning caseTuning(const scenario::Scenario& sc, const RobustnessSettings& s,
                                 double fsmpid_peak);

// Tunes, then runs the tuned gains on the whole case. Never throws: a failure is recorded.
CaseTuning runCaseTuning(const scenario::Scenario& sc, const RobustnessSettings& s,
                         double fsmpid_peak);

// The sweep's columns and meta table (as `spacearm sweep` writes them, without timings).
sweep::SweepData sweepFrame(const scenario::Scenario& sc, const scenario::SweepSettings& s);

}  // namespace spacearm::study
