// The claims audit: each claim of the paper, the evidence measured here, and a verdict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/RunMetrics.h"

namespace spacearm::report {

enum class Verdict { Holds, HoldsWithCaveat, DoesNotHold };

// "holds", "holds with caveat", "does not hold"; and the page's badge class of each.
std::string toString(Verdict v);
std::string badgeClass(Verdict v);

// What the audit knows of one finished run: the kind of case it belongs to (from the scenario,
// not from its name), its controller and settings, and its metrics.
struct AuditedRun {
  std::string case_name;
  std::string controller;
  bool exact_model = true;           // the controller computes with the plant's own parameters
  double model_error = 0;            // else: the largest relative error of its masses and inertias
  bool step_references = false;      // every reference is a set-point step
  std::vector<double> disturbance;   // the final disturbance torque per joint (empty: none)
  double k1 = 0, k2 = 0, delta = 0;  // the sliding-mode constants of the run
  std::vector<double> final_S;       // the sliding surface at the end of the run, per joint
  sim::RunMetrics metrics;

  bool disturbed() const;
};

// The model section's evidence: DEM equivalence in open loop.
struct ModelClaimsEvidence {
  std::optional<double> equivalence_max_dq;   // rad
  std::optional<double> equivalence_max_dee;  // m
};

struct Claim {
  std::string claim;     // what the paper says, and where
  std::string evidence;  // what this reproduction measured, each sentence from the numbers
  Verdict verdict = Verdict::DoesNotHold;
};

// Only the claims the runs hold evidence for: a report of other cases, or without some
// controller, leaves some out rather than judging them on nothing. Failed runs are not passed.
std::vector<Claim> auditClaims(const std::vector<AuditedRun>& runs,
                               const ModelClaimsEvidence& model);

}  // namespace spacearm::report
