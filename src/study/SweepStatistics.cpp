// Quartiles, fences and ECDF steps.
#include "study/SweepStatistics.h"

#include <algorithm>
#include <cmath>

namespace spacearm::study {

double quantile(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

BoxStatistics boxStatistics(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  BoxStatistics b;
  b.q1 = quantile(values, 0.25);
  b.median = quantile(values, 0.5);
  b.q3 = quantile(values, 0.75);
  const double iqr = b.q3 - b.q1, lo = b.q1 - 1.5 * iqr, hi = b.q3 + 1.5 * iqr;
  b.whisker_lo = b.q1;
  b.whisker_hi = b.q3;
  for (double v : values) {
    if (v < lo || v > hi) {
      b.outliers.push_back(v);
      continue;
    }
    b.whisker_lo = std::min(b.whisker_lo, v);
    b.whisker_hi = std::max(b.whisker_hi, v);
  }
  return b;
}

void ecdfSteps(std::vector<double> values, std::vector<double>& x, std::vector<double>& y) {
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  x.clear();
  y.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    x.push_back(values[i]);
    y.push_back(static_cast<double>(i) / n);
    x.push_back(values[i]);
    y.push_back(static_cast<double>(i + 1) / n);
  }
}

}  // namespace spacearm::study
