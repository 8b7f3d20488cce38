// The fuzzy gain scheduler of Section 4: (e, de) of one joint -> K'_p, K'_d, alpha -> K_P, K_D,
// K_I.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "control/Gains.h"

namespace spacearm::control {

// The seven linguistic terms of each input, in the order of the tables' rows and columns.
enum class InputTerm : std::uint8_t { NB, NM, NS, ZO, PS, PM, PB };
inline constexpr int kInputTermCount = 7;

// Consequents: Small / Big for K'_p and K'_d (Tables 1-2), 1 / 2 / 3 for alpha (Table 3).
enum class GainTerm : std::uint8_t { Small, Big };
enum class AlphaTerm : std::uint8_t { One, Two, Three };

// rules[i][j]: the consequent of "if e is term i and de is term j" (rows e, columns de).
template <class Term>
using RuleTable = std::array<std::array<Term, kInputTermCount>, kInputTermCount>;

RuleTable<GainTerm> table1KPN();     // Table 1, K'_p
RuleTable<GainTerm> table2KDN();     // Table 2, K'_d
RuleTable<AlphaTerm> table3Alpha();  // Table 3, alpha

// One input (e in rad or de in rad/s): Gaussian terms mu_k(x) = exp(-(x - c_k)^2 / (2 sigma^2)).
struct FuzzyInputParameters {
  // c_k = -1 + k/3, k = 0..6 (NB..PB): evenly over the universe.
  std::array<double, kInputTermCount> centres = {-1.0 + 0.0 / 3, -1.0 + 1.0 / 3, -1.0 + 2.0 / 3,
                                                 -1.0 + 3.0 / 3, -1.0 + 4.0 / 3, -1.0 + 5.0 / 3,
                                                 -1.0 + 6.0 / 3};
  double sigma = 0.3;  // reading: the paper's "variance 0.3" is MATLAB gaussmf's sigma
  double universe_min = -1.0;
  double universe_max = 1.0;
};

struct FuzzySchedulerParameters {
  FuzzyInputParameters error;       // e = q_d - q
  FuzzyInputParameters error_rate;  // de = dq_d - dq
  // Reading: inputs are clamped to the universe before inference. Unclamped evaluation is
  // Eqs. (39-41) as printed; either way the result is finite for finite inputs.
  bool clamp_to_universe = true;
  double small = 0.0;                                    // output centre of "Small" (K'_p, K'_d)
  double big = 1.0;                                      // output centre of "Big"
  std::array<double, 3> alpha_levels = {1.0, 2.0, 3.0};  // output centres of alpha 1, 2, 3
  RuleTable<GainTerm> KPN_rules = table1KPN();
  RuleTable<GainTerm> KDN_rules = table2KDN();
  RuleTable<AlphaTerm> alpha_rules = table3Alpha();
  GainRanges ranges;
  std::vector<GainRanges> joint_ranges;  // per active joint (empty: `ranges` for each)

  // The parameters of joint i's scheduler: `ranges` replaced by the joint's own.
  FuzzySchedulerParameters ofJoint(int i) const;
};

// What the scheduler gives for one joint at one instant.
struct ScheduledGains {
  double KPN = 0.0;    // K'_p (Eq. 39)
  double KDN = 0.0;    // K'_d (Eq. 40)
  double alpha = 0.0;  // alpha (Eq. 41)
  double KP = 0.0;     // K_P = K_Pmin + (K_Pmax - K_Pmin) K'_p
  double KD = 0.0;     // K_D = K_Dmin + (K_Dmax - K_Dmin) K'_d
  double KI = 0.0;     // K_I = K_P^2 / (alpha K_D) (Eq. 38)
  // The partial derivatives of K_P and K_D with respect to the inputs e and de (0 where an input
  // is clamped to its universe), so that dK/dt = dK/de de/dt + dK/d(de) d(de)/dt along a run.
  double KP_e = 0.0, KP_de = 0.0;
  double KD_e = 0.0, KD_de = 0.0;
};

// The grade of term k of an input at x, as plotted in Figure 5 (no clamping, no shift).
double membership(const FuzzyInputParameters& input, InputTerm term, double x);

// Product inference, singleton fuzzifier, centre-average defuzzifier over the 49 rules of each
// table (Eqs. 39-41). Each input's exponents are shifted by their minimum over the 7 terms
// before exponentiation: the common factor cancels, at least one grade is 1, and the result is
// never 0/0 (the plain formula is, once an input is beyond ~12.6). Infinite inputs give the
// limit; a NaN input gives NaN.
class FuzzyGainScheduler {
 public:
  explicit FuzzyGainScheduler(const FuzzySchedulerParameters& parameters = {});

  ScheduledGains evaluate(double e, double de) const;

  const FuzzySchedulerParameters& parameters() const { return parameters_; }

 private:
  using Grades = std::array<double, kInputTermCount>;
  // The grades at x, and into `slope` d(ln mu_k)/dx (all 0 where x is clamped).
  Grades grades(const FuzzyInputParameters& input, double x, Grades& slope) const;

  FuzzySchedulerParameters parameters_;
};

}  // namespace spacearm::control
