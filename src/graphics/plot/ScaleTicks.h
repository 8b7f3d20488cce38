// Ticks of log10 and symmetric-log axes: labelled decades, minor ticks, and their labels.
#pragma once

#include <string>
#include <vector>

#include "graphics/plot/Geometry.h"
#include "graphics/plot/Ticks.h"

namespace spacearm::graphics::plot {

// A labelled tick set of a non-linear axis and its unlabelled minor ticks.
struct ScaleTicks {
  TickSet major;  // values only (exact = false); labels are in `labels`
  TickLabels labels;
  std::vector<double> minor;
};

// The ticks of a log10 axis over [lo, hi], 0 < lo < hi.
// - Two or more decades 10^k inside: every `stride`-th of them labelled "10ᵏ" (counted from the
//   highest, so that the top decade keeps its label); the others are minor ticks, and with
//   stride 1 so are 2..9 x 10^k.
// - Fewer (a range under about a decade): 1, 2 and 5 x 10^k inside, labelled "m×10ᵏ" (or "10ᵏ"
//   for m = 1, "m" for k = 0), else every m x 10^k, 1 <= m <= 9; the other m x 10^k are minor.
// - Fewer than two of those either (e.g. [3.1, 3.9]): the linear ticks of extendedTicks.
// Throws std::invalid_argument for a range that is not positive, finite and increasing, or a
// stride below 1.
ScaleTicks logTicks(double lo, double hi, int stride = 1);

// The ticks of a symmetric-log axis (AxisScale SymLog, linear width c) over [lo, hi]: 0 when
// inside and ±10ᵏ for the decades 10^k >= c inside, every `stride`-th decade labelled (counted
// down from the largest |10ᵏ| of either side, the same k on both sides); the other decades and,
// with stride 1, 2..9 x 10^k beyond c are minor ticks. Fewer than two labelled ticks (a range
// within the linear part): the linear ticks of extendedTicks. Throws std::invalid_argument for
// a range that is not finite and increasing, c <= 0 or a stride below 1.
ScaleTicks symlogTicks(double lo, double hi, double c, int stride = 1);

// The automatic linear width of a symlog axis over these values (Figure.h): the decade
// 10^(floor(log10 max|v|) - 8), or that of the smallest non-zero |v| if larger; 1 when no
// value is finite and non-zero.
double symlogLinearWidth(const std::vector<double>& values);

// "10ᵏ" with superscript digits and U+207B for negative k: decadeLabel(-3) = "10⁻³".
std::string decadeLabel(int k);

}  // namespace spacearm::graphics::plot
