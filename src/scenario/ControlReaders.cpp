// The `controllers` list and the [control] table: the sampling, the sliding-mode terms, the gain
// ranges, the fuzzy scheduler and each controller's own gains.
#include "scenario/ControlReaders.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "base/JoinedText.h"
#include "control/ControllerKind.h"
#include "scenario/GainScale.h"
#include "scenario/JointValues.h"
#include "scenario/LimitReaders.h"
#include "scenario/ScenarioLimits.h"

namespace spacearm::scenario {

namespace {

template <class Term>
control::RuleTable<Term> readRules(const LocatedTable& t, const std::string& key,
                                   const control::RuleTable<Term>& fallback, const char* symbols) {
  if (!t.has(key)) return fallback;
  const auto rows = t.strings(key, 7, {});
  control::RuleTable<Term> table{};
  for (int i = 0; i < 7; ++i) {
    if (rows[i].size() != 7)
      t.fail(key, "row " + std::to_string(i + 1) + " must have 7 rule symbols (got \"" + rows[i] +
                      "\")");
    for (int j = 0; j < 7; ++j) {
      const char* at = std::strchr(symbols, std::toupper(static_cast<unsigned char>(rows[i][j])));
      if (!at || !*at)
        t.fail(key, "row " + std::to_string(i + 1) + ": '" + rows[i].substr(j, 1) +
                        "' is not one of " + symbols);
      table[i][j] = static_cast<Term>(at - symbols);
    }
  }
  return table;
}

void readFuzzyInput(const LocatedTable& t, control::FuzzyInputParameters& p) {
  t.allowOnly({"centres", "sigma", "universe"});
  const NumberRange value = closed(-kMaxGain, kMaxGain);
  const auto c =
      t.numbers("centres", {7}, std::vector<double>(p.centres.begin(), p.centres.end()), value);
  for (int k = 0; k < 7; ++k) {
    if (k > 0 && !(c[k] > c[k - 1])) t.fail("centres", "must be in increasing order");
    p.centres[k] = c[k];
  }
  p.sigma = t.number("sigma", p.sigma, positiveUpTo(kMaxGain));
  const auto u = t.numbers("universe", {2}, {p.universe_min, p.universe_max}, value);
  if (!(u[1] > u[0])) t.fail("universe", "must be [min, max] with min < max");
  p.universe_min = u[0];
  p.universe_max = u[1];
}

// Joint j's value: its own when given per joint, else the one for all.
double valueOf(const std::vector<double>& joints, double all, std::size_t j) {
  return joints.empty() ? all : joints[j];
}

// Each of the four bounds a number for all or per joint (JointValues.h).
void readRanges(const LocatedTable& t, const model::ManipulatorParameters& p,
                control::GainRanges& r, std::vector<control::GainRanges>& joints) {
  t.allowOnly({"KP_min", "KP_max", "KD_min", "KD_max"});
  // K_D is inverted by the laws (dq_r = dq_d + K_D^-1 (...)): its range stays away from 0.
  const auto kp_min = readJointValues(t, "KP_min", p, r.KP_min, kGain);
  const auto kp_max = readJointValues(t, "KP_max", p, r.KP_max, positiveUpTo(kMaxGain));
  const auto kd_min = readJointValues(t, "KD_min", p, r.KD_min, closed(1e-6, kMaxGain));
  const auto kd_max = readJointValues(t, "KD_max", p, r.KD_max, closed(1e-6, kMaxGain));
  joints.clear();
  const bool per_joint = !kp_min.empty() || !kp_max.empty() || !kd_min.empty() || !kd_max.empty();
  for (std::size_t j = 0; per_joint && j < static_cast<std::size_t>(p.armLinkCount()); ++j)
    joints.push_back({valueOf(kp_min, r.KP_min, j), valueOf(kp_max, r.KP_max, j),
                      valueOf(kd_min, r.KD_min, j), valueOf(kd_max, r.KD_max, j)});
  const std::vector<control::GainRanges> each = per_joint ? joints : std::vector{r};
  for (const control::GainRanges& g : each) {
    if (g.KP_max < g.KP_min) t.fail("KP_max", "must not be below KP_min");
    if (g.KD_max < g.KD_min) t.fail("KD_max", "must not be below KD_min");
  }
}

// Normalised gains K'_p, K'_d and the fuzzy output levels live in [0, 1] (Section 4): K_P and K_D
// are then inside their ranges.
const NumberRange kNormalised = closed(0, 1);
const NumberRange kAlpha = closed(1e-3, 1e3);

// K'_p, K'_d, alpha and a torque scale, each a number for all or per joint.
void readFixedGains(const LocatedTable& t, const model::ManipulatorParameters& p,
                    control::FixedGainParameters& g) {
  t.allowOnly({"KPN", "KDN", "alpha", "scale"});
  control::NormalizedGains& all = g.normalized;
  const auto kpn = readJointValues(t, "KPN", p, all.KPN, kNormalised);
  const auto kdn = readJointValues(t, "KDN", p, all.KDN, kNormalised);
  const auto alpha = readJointValues(t, "alpha", p, all.alpha, kAlpha);
  g.joint_normalized.clear();
  if (!kpn.empty() || !kdn.empty() || !alpha.empty())
    for (std::size_t j = 0; j < static_cast<std::size_t>(p.armLinkCount()); ++j)
      g.joint_normalized.push_back(
          {valueOf(kpn, all.KPN, j), valueOf(kdn, all.KDN, j), valueOf(alpha, all.alpha, j)});
  double scale = 1.0;
  g.joint_scale = readJointValues(t, "scale", p, scale, positiveUpTo(kMaxGain));
  if (g.joint_scale.empty() && scale != 1.0)
    g.joint_scale.assign(static_cast<std::size_t>(p.armLinkCount()), scale);
}

// mode and rate: continuous control, or sampled at `rate` within the bound on samples.
void readSampling(const LocatedTable& t, Scenario& sc) {
  const std::string mode = t.string("mode", "continuous");
  if (mode == "sampled") {
    sc.sample_rate = t.number("rate", 1000.0, closed(1e-3, 1e6, "Hz"));
    if (sc.run.duration * *sc.sample_rate > kMaxSamples)
      t.fail("rate", "duration x rate must be at most 1e7 control samples (got " +
                         shortText(sc.run.duration * *sc.sample_rate) + ")");
  } else if (mode != "continuous") {
    t.fail("mode", "must be \"continuous\" or \"sampled\" (got \"" + mode + "\")");
  } else if (t.has("rate")) {
    t.fail("rate", "only applies with mode = \"sampled\"");
  }
}

void readSlidingMode(const LocatedTable& t, const model::ManipulatorParameters& p,
                     control::SlidingModeParameters& s) {
  s.joint_k1 = readJointValues(t, "k1", p, s.k1, kGain);
  s.joint_k2 = readJointValues(t, "k2", p, s.k2, kGain);
  s.joint_delta = readJointValues(t, "delta", p, s.delta, closed(1e-9, 1e3));
  const std::string robust = t.string("robust_term", "sat");
  if (robust == "sat")
    s.robust_term = control::RobustTerm::Saturation;
  else if (robust == "sgn")
    s.robust_term = control::RobustTerm::Sign;
  else
    t.fail("robust_term", "must be \"sat\" or \"sgn\" (got \"" + robust + "\")");
}

// [control.fuzzy]: the scheduler's inputs, output levels and rule tables.
void readFuzzy(const LocatedTable& f, control::FuzzySchedulerParameters& p) {
  f.allowOnly({"error", "error_rate", "clamp_to_universe", "small", "big", "alpha_levels",
               "KPN_rules", "KDN_rules", "alpha_rules"});
  if (auto e = f.table("error")) readFuzzyInput(*e, p.error);
  if (auto e = f.table("error_rate")) readFuzzyInput(*e, p.error_rate);
  p.clamp_to_universe = f.boolean("clamp_to_universe", p.clamp_to_universe);
  p.small = f.number("small", p.small, kNormalised);
  p.big = f.number("big", p.big, kNormalised);
  const auto a = f.numbers("alpha_levels", {3},
                           {p.alpha_levels[0], p.alpha_levels[1], p.alpha_levels[2]}, kAlpha);
  for (int k = 0; k < 3; ++k) p.alpha_levels[k] = a[k];
  p.KPN_rules = readRules(f, "KPN_rules", p.KPN_rules, "SB");
  p.KDN_rules = readRules(f, "KDN_rules", p.KDN_rules, "SB");
  p.alpha_rules = readRules(f, "alpha_rules", p.alpha_rules, "123");
}

void readLiteral(const LocatedTable& l, control::LiteralReadingParameters& p) {
  l.allowOnly({"lambda1", "lambda2", "lambda3", "robust_sign"});
  const NumberRange lambda = closed(-kMaxGain, kMaxGain);
  p.lambda1 = l.number("lambda1", p.lambda1, lambda);
  p.lambda2 = l.number("lambda2", p.lambda2, lambda);
  p.lambda3 = l.number("lambda3", p.lambda3, lambda);
  p.robust_sign = l.number("robust_sign", p.robust_sign, closed(-1, 1));
  if (p.robust_sign != 1 && p.robust_sign != -1) l.fail("robust_sign", "must be 1 or -1");
}

// gain_scale: "none" (the gains as given) or "inertia" (GainScale.h), at the initial pose.
void readGainScale(const LocatedTable& t, Scenario& sc) {
  const std::string scale = t.string("gain_scale", "none");
  if (scale == "none") return;
  if (scale != "inertia")
    t.fail("gain_scale", "must be \"none\" or \"inertia\" (got \"" + scale + "\")");
  const int n = sc.system.armLinkCount();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n && k < sc.initial.q.size(); ++k) q[k] = sc.initial.q[k];
  sc.gain_scale = inertiaGainScale(sc.system, q);
  applyGainScale(*sc.gain_scale, sc.control);
}

// [control.gjm-rmrc] joint_law: the joint law under gjm-rmrc (ctc unless given).
void readRmrcJointLaw(const LocatedTable& g, control::ControllerSettings& c) {
  g.allowOnly({"joint_law"});
  if (!g.has("joint_law")) return;
  const std::string name = g.string("joint_law", control::nameOf(c.rmrc_joint_law));
  const std::optional<control::ControllerKind> kind = control::controllerKindNamed(name);
  if (!kind || !control::isJointLaw(*kind))
    g.fail("joint_law", "unknown joint law \"" + name +
                            "\" (known: " + control::joinedNames(control::jointLawKinds()) + ")");
  c.rmrc_joint_law = *kind;
}

// A warning for each sub-table of [control] that no law of the scenario reads.
void warnUnreadTables(const LocatedTable& t, Scenario& sc) {
  // A table none of the listed controllers (nor gjm-rmrc's joint law) reads is a warning (it
  // does no harm, but the user likely meant another controller).
  const std::vector<control::ControllerKind> laws =
      control::lawsEvaluated(sc.controllers, sc.control.rmrc_joint_law);
  for (const control::ControlTable table : control::allControlTables()) {
    const std::string key = control::keyOf(table);
    if (!t.has(key)) continue;
    if (!control::anyReads(laws, table)) {
      const Location& at = t.node(key)->source();
      const bool joint_law_table = table != control::ControlTable::GjmRmrc;
      sc.warnings.push_back(sc.source + ":" + std::to_string(at.begin.line) + ":" +
                            std::to_string(at.begin.column) + ": " + t.qualified(key) +
                            ": has no effect: only " +
                            control::joinedNames(control::readersOf(table)) +
                            (joint_law_table ? " (also as gjm-rmrc's joint_law)" : "") +
                            " read it, and none is listed");
    }
  }
}

}  // namespace

void readControllers(const LocatedTable& top, Scenario& sc) {
  if (!top.has("controllers")) return;  // the default, open loop
  const std::vector<std::string> names = top.strings("controllers", 0, {});
  if (names.empty()) top.fail("controllers", "must name at least one controller");
  sc.controllers.clear();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Location& at = top.node("controllers")->as_array()->get(i)->source();
    const std::optional<control::ControllerKind> kind = control::controllerKindNamed(names[i]);
    if (!kind)
      top.fail(at, "controllers[" + std::to_string(i) + "]",
               "unknown controller \"" + names[i] +
                   "\" (known: " + control::joinedNames(control::allControllerKinds()) + ")");
    if (std::find(sc.controllers.begin(), sc.controllers.end(), *kind) != sc.controllers.end())
      top.fail(at, "controllers[" + std::to_string(i) + "]",
               "\"" + names[i] + "\" is listed twice");
    sc.controllers.push_back(*kind);
  }
}

void readControl(const LocatedTable& t, Scenario& sc) {
  t.allowOnly({"mode", "rate", "k1", "k2", "delta", "robust_term", "gain_scale", "gain_ranges",
               "fuzzy", "smpid", "pid", "ctc", "literal", "gjm-rmrc", "torque_limit", "saturate",
               "anti_windup"});
  readTorqueLimits(t, sc);
  auto& c = sc.control;
  const model::ManipulatorParameters& arm = sc.system;
  readSampling(t, sc);
  readSlidingMode(t, arm, c.sliding_mode);
  if (auto r = t.table("gain_ranges")) {
    readRanges(*r, arm, c.fuzzy.ranges, c.fuzzy.joint_ranges);
    c.smpid.ranges = c.pid.gains.ranges = c.fuzzy.ranges;
    c.smpid.joint_ranges = c.pid.gains.joint_ranges = c.fuzzy.joint_ranges;
  }
  if (auto f = t.table("fuzzy")) readFuzzy(*f, c.fuzzy);
  if (auto g = t.table("smpid")) readFixedGains(*g, arm, c.smpid);
  if (auto g = t.table("pid")) readFixedGains(*g, arm, c.pid.gains);
  if (auto g = t.table("ctc")) {
    g->allowOnly({"omega"});
    c.ctc.joint_omega =
        readJointValues(*g, "omega", arm, c.ctc.omega, positiveUpTo(kMaxFrequency, "rad/s"));
  }
  if (auto l = t.table("literal")) readLiteral(*l, c.literal);
  if (auto g = t.table("gjm-rmrc")) readRmrcJointLaw(*g, c);
  readGainScale(t, sc);
  warnUnreadTables(t, sc);
}

}  // namespace spacearm::scenario
