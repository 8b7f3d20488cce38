// The claims audit: each claim of the paper, the evidence measured here, and a verdict.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "control/ControllerKind.h"
#include "control/EndEffectorTask.h"
#include "sim/RunMetrics.h"
#include "study/GainComparison.h"

namespace spacearm::study {

enum class Verdict { Holds, HoldsWithCaveat, DoesNotHold };

// "holds", "holds with caveat", "does not hold"; and the page's badge class of each.
std::string toString(Verdict v);
std::string badgeClass(Verdict v);

// What the audit knows of one finished run: the kind of case it belongs to (from the scenario,
// not from its name), its controller and settings, and its metrics.
struct AuditedRun {
  std::string case_name;
  control::ControllerKind controller = control::ControllerKind::Fsmpid;
  bool paper_system = true;          // the plant is the paper's Table 4 system
  bool exact_model = true;           // the controller computes with the plant's own parameters
  double model_error = 0;            // else: the largest relative error of its masses and inertias
  bool step_references = false;      // every reference is a set-point step
  std::vector<double> disturbance;   // the final disturbance torque per joint (empty: none)
  double k1 = 0, k2 = 0, delta = 0;  // the sliding-mode constants of the run
  std::vector<double> final_S;       // the sliding surface at the end of the run, per joint
  // An end-effector task's runs (gjm-rmrc with a [[task]]): its mode, and the largest travel of
  // a joint, |q(T) - q(0)| (rad), with that joint's index (from 0).
  std::optional<control::TaskMode> task_mode;
  double joint_travel_max = 0;
  std::size_t joint_travel_joint = 0;
  sim::RunMetrics metrics;

  bool disturbed() const;
};

// The model section's evidence: DEM equivalence in open loop.
struct ModelClaimsEvidence {
  std::optional<double> equivalence_max_dq;   // rad
  std::optional<double> equivalence_max_dee;  // m
};

// The robustness and tuning study's evidence: fsmpid over the sweep's drawn plants, and fsmpid
// against the centre and the tuned fixed gains per metric and case.
struct RobustnessClaimsEvidence {
  std::string sweep_case;
  double sweep_duration = 0;      // s
  double spread = 0;              // each drawn parameter within +-spread of the model
  long runs = 0;                  // per controller
  long fsmpid_ok = 0;             // fsmpid's runs that finished
  long fsmpid_settled = 0;        // of them, those whose every joint settled in the 2 % band
  double fsmpid_worst_sse = NAN;  // the largest steady-state error over them (rad)
  double fsmpid_iae_median = NAN, fsmpid_iae_max = NAN;  // IAE summed over the joints
  double smpid_iae_median = NAN;                         // NaN: smpid not swept
  int tune_evaluations = 0;
  std::vector<MetricComparison> comparisons;
};

struct Claim {
  std::string claim;     // what the paper says, and where
  std::string evidence;  // what this reproduction measured, each sentence from the numbers
  Verdict verdict = Verdict::DoesNotHold;
};

// Only the claims the runs hold evidence for: a report of other cases, or without some
// controller, leaves some out rather than judging them on nothing. Failed runs are not passed.
// The claims are the paper's on its system: when some runs simulate the Table 4 system, only
// those are judged (the other systems are beyond the paper and have cases of their own length).
// With the study's evidence the uncertainty and the fuzzy-tuning claims rest on it too. Beyond
// the paper, the reaction null space's claim (no base rotation) is judged on the task runs of any
// system, when a run in mode rns is among them.
std::vector<Claim> auditClaims(const std::vector<AuditedRun>& runs,
                               const ModelClaimsEvidence& model,
                               const std::optional<RobustnessClaimsEvidence>& robustness = {});

}  // namespace spacearm::study
