// The decision variables of each law tune takes, and a point written into a scenario.
#include "tune/TuneSpace.h"

#include <algorithm>
#include <stdexcept>

#include "model/JointNames.h"
#include "model/JointNumbering.h"

namespace spacearm::tune {

namespace {

using control::ControllerKind;

constexpr double kOmegaFactor = 10.0;  // ctc's w: the scenario's, divided and multiplied by this
constexpr double kScaleMin = 0.1, kScaleMax = 10.0;

// fsmpid and fsmpid-literal schedule their gains within [control.gain_ranges]: what is tuned is
// the span.
bool scalesRanges(ControllerKind kind) {
  return kind == ControllerKind::Fsmpid || kind == ControllerKind::FsmpidLiteral;
}

int jointsOf(const scenario::Scenario& sc) {
  return sc.system.armLinkCount();
}

// "[elbow_joint]", or "[3]" for a joint without a name.
std::string jointSuffix(const scenario::Scenario& sc, int k) {
  const std::string name = model::jointName(sc.system, k);
  return "[" + (name.empty() ? model::jointLabel(k) : name) + "]";
}

control::FixedGainParameters& fixedGains(scenario::Scenario& sc, ControllerKind kind) {
  return kind == ControllerKind::Pid ? sc.control.pid.gains : sc.control.smpid;
}

const control::FixedGainParameters& fixedGains(const scenario::Scenario& sc, ControllerKind kind) {
  return kind == ControllerKind::Pid ? sc.control.pid.gains : sc.control.smpid;
}

// K'_p, K'_d, alpha of one joint (or of all, k < 0).
void fixedGainVariables(const scenario::Scenario& sc, const TuneSpaceSettings& s, int k,
                        std::vector<TuneVariable>& out) {
  const control::FixedGainParameters& g = fixedGains(sc, s.controller);
  const control::GainRanges& r = k < 0 ? g.ranges : g.rangesOf(k);
  const control::NormalizedGains& own = k < 0 ? g.normalized : g.normalizedOf(k);
  const std::string suffix = k < 0 ? "" : jointSuffix(sc, k);
  TuneVariable kp{"KPN" + suffix, 0, 1}, kd{"KDN" + suffix, 0, 1}, alpha{"alpha" + suffix};
  if (r.KP_min == r.KP_max) kp.lower = kp.upper = own.KPN;
  if (r.KD_min == r.KD_max) kd.lower = kd.upper = own.KDN;
  if (s.alpha_range) {
    std::tie(alpha.lower, alpha.upper) = *s.alpha_range;
  } else {
    const auto& levels = sc.control.fuzzy.alpha_levels;
    alpha.lower = *std::min_element(levels.begin(), levels.end());
    alpha.upper = *std::max_element(levels.begin(), levels.end());
  }
  out.insert(out.end(), {kp, kd, alpha});
}

double ownOmega(const scenario::Scenario& sc, int k) {
  const auto& ctc = sc.control.ctc;
  return k < 0 || ctc.joint_omega.empty() ? ctc.omega : ctc.joint_omega[k];
}

// The joints each variable group is for: -1 (every joint at once), or 0..n-1.
std::vector<int> groups(const scenario::Scenario& sc, const TuneSpaceSettings& s) {
  if (!s.per_joint) return {-1};
  std::vector<int> k(jointsOf(sc));
  for (int i = 0; i < jointsOf(sc); ++i) k[i] = i;
  return k;
}

}  // namespace

bool isTunable(ControllerKind kind) {
  return scalesRanges(kind) || kind == ControllerKind::Smpid || kind == ControllerKind::Pid ||
         kind == ControllerKind::Ctc;
}

std::string tunableList() {
  std::vector<ControllerKind> kinds;
  for (ControllerKind k : control::allControllerKinds())
    if (isTunable(k)) kinds.push_back(k);
  std::string out;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out += (i == 0 ? "" : i + 1 == kinds.size() ? " or " : ", ") + control::nameOf(kinds[i]);
  return out;
}

std::vector<TuneVariable> tuneVariables(const scenario::Scenario& sc, const TuneSpaceSettings& s) {
  std::vector<TuneVariable> v;
  for (int k : groups(sc, s)) {
    const std::string suffix = k < 0 ? "" : jointSuffix(sc, k);
    switch (s.controller) {
      case ControllerKind::Smpid:
      case ControllerKind::Pid:
        fixedGainVariables(sc, s, k, v);
        break;
      case ControllerKind::Ctc: {
        const double w = ownOmega(sc, k);
        TuneVariable omega{"omega" + suffix, w / kOmegaFactor, w * kOmegaFactor, true};
        if (s.omega_range) std::tie(omega.lower, omega.upper) = *s.omega_range;
        v.push_back(omega);
        break;
      }
      case ControllerKind::Fsmpid:
      case ControllerKind::FsmpidLiteral: {
        const auto [lo, hi] = s.scale_range.value_or(std::make_pair(kScaleMin, kScaleMax));
        v.push_back({"KP_scale" + suffix, lo, hi, true});
        v.push_back({"KD_scale" + suffix, lo, hi, true});
        break;
      }
      default:
        throw std::invalid_argument("tune: " + control::nameOf(s.controller) +
                                    " has nothing to tune (tune takes " + tunableList() + ")");
    }
  }
  return v;
}

std::vector<double> ownPoint(const scenario::Scenario& sc, const TuneSpaceSettings& s) {
  std::vector<double> x;
  for (int k : groups(sc, s)) {
    if (s.controller == ControllerKind::Ctc) {
      x.push_back(ownOmega(sc, k));
    } else if (scalesRanges(s.controller)) {
      x.insert(x.end(), {1.0, 1.0});
    } else {
      const control::FixedGainParameters& g = fixedGains(sc, s.controller);
      const control::NormalizedGains& own = k < 0 ? g.normalized : g.normalizedOf(k);
      x.insert(x.end(), {own.KPN, own.KDN, own.alpha});
    }
  }
  return x;
}

void applyPoint(scenario::Scenario& sc, const TuneSpaceSettings& s, const std::vector<double>& x) {
  const int n = jointsOf(sc);
  const std::size_t width = s.controller == ControllerKind::Ctc ? 1
                            : scalesRanges(s.controller)        ? 2
                                                                : 3;
  if (x.size() != width * (s.per_joint ? n : 1))
    throw std::invalid_argument("tune: a point of " + std::to_string(x.size()) + " values");
  const auto at = [&](int k, std::size_t i) { return x[(s.per_joint ? k : 0) * width + i]; };
  control::ControllerSettings& c = sc.control;
  if (s.controller == ControllerKind::Ctc) {
    c.ctc.omega = at(0, 0);
    c.ctc.joint_omega.clear();
    if (s.per_joint)
      for (int k = 0; k < n; ++k) c.ctc.joint_omega.push_back(at(k, 0));
  } else if (scalesRanges(s.controller)) {
    // Each joint's own ranges (the shared ones when none is given) times the joint's factors.
    std::vector<control::GainRanges> ranges;
    for (int k = 0; k < n; ++k) {
      control::GainRanges r =
          c.fuzzy.joint_ranges.empty() ? c.fuzzy.ranges : c.fuzzy.joint_ranges[k];
      r.KP_min *= at(k, 0);
      r.KP_max *= at(k, 0);
      r.KD_min *= at(k, 1);
      r.KD_max *= at(k, 1);
      ranges.push_back(r);
    }
    if (!s.per_joint && c.fuzzy.joint_ranges.empty()) {
      c.fuzzy.ranges = ranges.at(0);
    } else {
      c.fuzzy.joint_ranges = ranges;
    }
  } else {
    control::FixedGainParameters& law = fixedGains(sc, s.controller);
    law.joint_normalized.clear();
    law.normalized = {at(0, 0), at(0, 1), at(0, 2)};
    if (s.per_joint)
      for (int k = 0; k < n; ++k) law.joint_normalized.push_back({at(k, 0), at(k, 1), at(k, 2)});
  }
}

}  // namespace spacearm::tune
