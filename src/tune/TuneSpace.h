// What `spacearm tune` searches for each law: the named variables, their box, the scenario's own
// values, and how a point is written into a scenario.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/ControllerKind.h"
#include "scenario/Scenario.h"

namespace spacearm::tune {

// One decision variable. A logarithmic one is searched over [log lower, log upper], so that a
// factor of 10 is as far up as down (ctc's w, the scales of fsmpid's gain ranges).
struct TuneVariable {
  std::string name;  // "KPN", or "KPN[elbow_joint]" / "KPN[3]" when tuned joint by joint
  double lower = 0, upper = 1;
  bool logarithmic = false;
};

// Which law and how: one value of each variable for every joint, or one per joint.
struct TuneSpaceSettings {
  control::ControllerKind controller = control::ControllerKind::Smpid;
  bool per_joint = false;
  // alpha's range (smpid, pid); none: the fuzzy scheduler's alpha levels.
  std::optional<std::pair<double, double>> alpha_range;
  // w's range (ctc); none: the scenario's w divided and multiplied by 10.
  std::optional<std::pair<double, double>> omega_range;
  // The range of the factors on fsmpid's K_P and K_D ranges; none: 0.1 to 10.
  std::optional<std::pair<double, double>> scale_range;
};

// The laws tune takes: fsmpid and fsmpid-literal (the scales of their gain ranges), smpid and
// pid (K'_p, K'_d, alpha) and ctc (w).
bool isTunable(control::ControllerKind kind);
// "fsmpid, smpid, pid, ctc or fsmpid-literal".
std::string tunableList();

// The variables, in the order of a point: for smpid and pid K'_p, K'_d, alpha (each joint's three
// in turn when per joint); for ctc w; for fsmpid KP_scale and KD_scale (the factors on the
// scenario's [control.gain_ranges]: KP_min and KP_max both times KP_scale). K'_p (K'_d) is held
// at the scenario's value when its range is one value.
std::vector<TuneVariable> tuneVariables(const scenario::Scenario& sc, const TuneSpaceSettings& s);
// The scenario's own point (fsmpid's: the factors 1).
std::vector<double> ownPoint(const scenario::Scenario& sc, const TuneSpaceSettings& s);
// Writes the point into `sc` (which holds the scenario's own values, from which fsmpid's factors
// are taken): per-joint values of the law replaced, per-joint ranges and scales kept.
void applyPoint(scenario::Scenario& sc, const TuneSpaceSettings& s, const std::vector<double>& x);

}  // namespace spacearm::tune
