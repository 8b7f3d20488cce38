// Tick positions by the Extended Wilkinson algorithm (Talbot, Lin & Hanrahan 2010).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace spacearm::graphics::plot {

struct TickOptions {
  // Nice step bases, most preferred first, and the weights of simplicity, coverage, density and
  // legibility: the paper's (and R labeling::extended's) defaults.
  std::vector<double> Q = {1, 5, 2, 2.5, 4, 3};
  std::array<double, 4> w = {0.25, 0.2, 0.5, 0.05};
  bool only_loose = false;   // if set, the ticks must cover [dmin, dmax]
  bool only_inside = false;  // if set, the ticks must lie in [dmin, dmax] (an axis's range);
                             // if no labelling does, the constraint is dropped
};

// A labelling: ticks lmin, lmin + lstep, ..., lmax. Each value is also held exactly as a
// decimal, values[i] == mantissas[i] * 10^exp10 (the nearest double to it), so that labels are
// written from integers and never show binary rounding (no 0.30000000000000004).
struct TickSet {
  std::vector<double> values;
  std::vector<std::int64_t> mantissas;
  int exp10 = 0;
  double lmin = 0.0, lmax = 0.0, lstep = 0.0;
  double score = 0.0;
  bool exact = true;  // false only for absurd ranges whose mantissas would overflow

  // The ticks with lo - tol <= value <= hi + tol (tol = 1e-9 of the range), exact form kept.
  TickSet within(double lo, double hi) const;
};

// The best labelling of [dmin, dmax] with about m ticks (m >= 2), searched with the paper's
// pruning bounds on each score term. Legibility is taken as 1, as in the reference R
// implementation; the caller checks that labels do not overlap and asks for fewer if they do.
// A range narrower than 100 machine epsilons gives m equally spaced values (as R does).
TickSet extendedTicks(double dmin, double dmax, int m, const TickOptions& options = {});

// The four score terms of the paper (public for tests and for explaining a choice).
namespace extended {
double simplicity(std::size_t qi, std::size_t nq, int j, double lmin, double lmax, double lstep);
double simplicityMax(std::size_t qi, std::size_t nq, int j);
double coverage(double dmin, double dmax, double lmin, double lmax);
double coverageMax(double dmin, double dmax, double span);
double density(int k, int m, double dmin, double dmax, double lmin, double lmax);
double densityMax(int k, int m);
}  // namespace extended

// Labels of a tick set, all with the same number of decimals (the fewest that write every
// value exactly), negative numbers with U+2212 MINUS SIGN. When the values are large (|v| >=
// 1e5) or would need more than three decimals, they are written divided by 10^scale_exp and
// the axis shows "×10^scale_exp" once (see scaleSuffix).
struct TickLabels {
  std::vector<std::string> labels;
  int scale_exp = 0;  // 0: no common factor
};
TickLabels labelTicks(const TickSet& ticks);

// "×10⁻³" for scale_exp = -3 (superscript digits), "" for 0.
std::string scaleSuffix(int scale_exp);

}  // namespace spacearm::graphics::plot
