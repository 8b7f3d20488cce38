// The summaries the sweep page draws: box-plot statistics (Tukey's fences) and the empirical CDF.
#pragma once

#include <vector>

namespace spacearm::study {

struct BoxStatistics {
  double q1 = 0, median = 0, q3 = 0;
  double whisker_lo = 0, whisker_hi = 0;  // the furthest values within 1.5 IQR of the box
  std::vector<double> outliers;           // the values beyond, ascending
};

// The p-quantile (0 <= p <= 1) of ascending `sorted` (not empty), interpolated linearly between
// order statistics at (n - 1) p (Hyndman and Fan's type 7, R's and NumPy's default).
double quantile(const std::vector<double>& sorted, double p);

// Of `values` (not empty, finite).
BoxStatistics boxStatistics(std::vector<double> values);

// The ECDF of `values` (not empty) as a step polyline: from (v_0, 0) up to (v_{n-1}, 1), rising
// by 1/n at each value.
void ecdfSteps(std::vector<double> values, std::vector<double>& x, std::vector<double>& y);

}  // namespace spacearm::study
