// Tables 1-3 as printed, and the centre-average evaluation of Eqs. (39-41) with shifted exponents.
#include "control/FuzzyGainScheduler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace spacearm::control {

namespace {

constexpr GainTerm S = GainTerm::Small;
constexpr GainTerm B = GainTerm::Big;
constexpr AlphaTerm A1 = AlphaTerm::One;
constexpr AlphaTerm A2 = AlphaTerm::Two;
constexpr AlphaTerm A3 = AlphaTerm::Three;

// Beyond this an input has long reached its limit; bounding it keeps the exponents finite.
constexpr double kLargestInput = 1e300;

void checkInput(const FuzzyInputParameters& input, const char* name) {
  const std::string prefix = std::string("fuzzy scheduler ") + name + ": ";
  if (!(input.sigma > 0) || !std::isfinite(input.sigma))
    throw std::invalid_argument(prefix + "sigma must be positive and finite");
  if (!(input.universe_min < input.universe_max))
    throw std::invalid_argument(prefix + "universe_min must be below universe_max");
  for (double c : input.centres)
    if (!std::isfinite(c)) throw std::invalid_argument(prefix + "centres must be finite");
}

}  // namespace

// clang-format off
RuleTable<GainTerm> table1KPN() {
  return {{{S, B, B, B, B, B, S},
           {S, B, B, B, B, B, S},
           {S, S, B, B, B, S, S},
           {S, S, S, B, S, S, S},
           {S, S, B, B, B, S, S},
           {S, B, B, B, B, B, S},
           {S, B, B, B, B, B, S}}};
}

RuleTable<GainTerm> table2KDN() {
  return {{{B, S, S, S, S, S, B},
           {B, B, S, S, S, B, B},
           {B, B, B, S, B, B, B},
           {B, B, B, B, B, B, B},
           {B, B, B, S, B, B, B},
           {B, B, S, S, S, B, B},
           {B, S, S, S, S, S, B}}};
}

RuleTable<AlphaTerm> table3Alpha() {
  return {{{A1, A1, A1, A1, A1, A1, A1},
           {A2, A2, A1, A1, A1, A2, A2},
           {A3, A2, A2, A1, A2, A2, A3},
           {A3, A3, A2, A2, A2, A3, A3},
           {A3, A2, A2, A1, A2, A2, A3},
           {A2, A2, A1, A1, A1, A2, A2},
           {A1, A1, A1, A1, A1, A1, A1}}};
}
// clang-format on

double membership(const FuzzyInputParameters& input, InputTerm term, double x) {
  const double d = x - input.centres[static_cast<int>(term)];
  return std::exp(-d * d / (2 * input.sigma * input.sigma));
}

FuzzySchedulerParameters FuzzySchedulerParameters::ofJoint(int i) const {
  FuzzySchedulerParameters p = *this;
  p.ranges = control::ofJoint(joint_ranges, ranges, i);
  p.joint_ranges.clear();
  return p;
}

FuzzyGainScheduler::FuzzyGainScheduler(const FuzzySchedulerParameters& parameters)
    : parameters_(parameters) {
  checkInput(parameters_.error, "error");
  checkInput(parameters_.error_rate, "error_rate");
  const GainRanges& r = parameters_.ranges;
  if (!(r.KP_min <= r.KP_max) || !(r.KD_min <= r.KD_max) || !(r.KD_min > 0))
    throw std::invalid_argument(
        "fuzzy scheduler ranges: need KP_min <= KP_max and 0 < KD_min <= KD_max");
  for (double a : parameters_.alpha_levels)
    if (!(a > 0)) throw std::invalid_argument("fuzzy scheduler: alpha levels must be positive");
}

FuzzyGainScheduler::Grades FuzzyGainScheduler::grades(const FuzzyInputParameters& input, double x,
                                                      Grades& slope) const {
  const double raw = x;
  if (parameters_.clamp_to_universe)
    x = std::clamp(x, input.universe_min, input.universe_max);
  else
    x = std::clamp(x, -kLargestInput, kLargestInput);  // NaN stays NaN
  const bool clamped = x != raw;
  // Exponent of term k relative to term 0: ((x - c_k)^2 - (x - c_0)^2) / (2 sigma^2), written
  // without squaring x so that it stays finite and accurate far from the centres.
  const double c0 = input.centres[0];
  const double scale = 1.0 / (2 * input.sigma * input.sigma);
  Grades exponent;
  double lowest = 0;
  for (int k = 0; k < kInputTermCount; ++k) {
    const double ck = input.centres[k];
    exponent[k] = k == 0 ? 0.0 : (c0 - ck) * (2 * x - ck - c0) * scale;
    lowest = std::min(lowest, exponent[k]);
  }
  Grades mu;
  for (int k = 0; k < kInputTermCount; ++k) {
    mu[k] = std::exp(lowest - exponent[k]);
    // The shift is a factor common to every grade: it cancels in the ratios, and so in their
    // derivatives, which are those of the plain Gaussians.
    slope[k] = clamped ? 0.0 : -(x - input.centres[k]) / (input.sigma * input.sigma);
  }
  return mu;
}

ScheduledGains FuzzyGainScheduler::evaluate(double e, double de) const {
  Grades slope_e, slope_de;
  const Grades mu_e = grades(parameters_.error, e, slope_e);
  const Grades mu_de = grades(parameters_.error_rate, de, slope_de);
  const auto gain_centre = [this](GainTerm t) {
    return t == GainTerm::Big ? parameters_.big : parameters_.small;
  };
  // Sums of w, w c and their derivatives d/de (w g_i), d/d(de) (w h_j), for each ratio
  // K' = sum w c / sum w: dK'/dx = (d(sum w c)/dx - K' d(sum w)/dx) / sum w.
  double weights = 0, sum_KPN = 0, sum_KDN = 0, sum_alpha = 0;
  double weights_e = 0, weights_de = 0, KPN_e = 0, KPN_de = 0, KDN_e = 0, KDN_de = 0;
  for (int i = 0; i < kInputTermCount; ++i)
    for (int j = 0; j < kInputTermCount; ++j) {
      const double w = mu_e[i] * mu_de[j];  // product inference
      const double w_e = w * slope_e[i], w_de = w * slope_de[j];
      const double cp = gain_centre(parameters_.KPN_rules[i][j]);
      const double cd = gain_centre(parameters_.KDN_rules[i][j]);
      weights += w;
      weights_e += w_e;
      weights_de += w_de;
      sum_KPN += w * cp;
      KPN_e += w_e * cp;
      KPN_de += w_de * cp;
      sum_KDN += w * cd;
      KDN_e += w_e * cd;
      KDN_de += w_de * cd;
      sum_alpha += w * parameters_.alpha_levels[static_cast<int>(parameters_.alpha_rules[i][j])];
    }
  ScheduledGains g;
  g.KPN = sum_KPN / weights;
  g.KDN = sum_KDN / weights;
  g.alpha = sum_alpha / weights;
  const JointGains j = toJointGains(parameters_.ranges, {g.KPN, g.KDN, g.alpha});
  g.KP = j.KP;
  g.KD = j.KD;
  g.KI = j.KI;
  const GainRanges& r = parameters_.ranges;
  g.KP_e = (r.KP_max - r.KP_min) * (KPN_e - g.KPN * weights_e) / weights;
  g.KP_de = (r.KP_max - r.KP_min) * (KPN_de - g.KPN * weights_de) / weights;
  g.KD_e = (r.KD_max - r.KD_min) * (KDN_e - g.KDN * weights_e) / weights;
  g.KD_de = (r.KD_max - r.KD_min) * (KDN_de - g.KDN * weights_de) / weights;
  return g;
}

}  // namespace spacearm::control
