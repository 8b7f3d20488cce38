// Extended Wilkinson: the search over (q, j, k, z, start) with its pruning, and exact labels.
#include "graphics/plot/Ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "graphics/plot/TextFormat.h"

namespace spacearm::graphics::plot {
namespace {

// R's labeling takes eps as an absolute 2.2e-14; here it is relative (to the step, to the data's
// magnitude), so that the search stays scale-free at rounding-level data (errors of 1e-14 rad).
constexpr double kEps = std::numeric_limits<double>::epsilon() * 100.0;

// 10^e exactly for |e| <= 22 (every such power is a double), else the nearest.
double pow10(int e) {
  static constexpr double table[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (e >= 0 && e <= 22) return table[e];
  if (e < 0 && e >= -22) return 1.0 / table[-e];
  return std::pow(10.0, e);
}

// m * 10^e as the nearest double (one correctly rounded operation on exact operands).
double decimalValue(std::int64_t m, int e) {
  const double dm = static_cast<double>(m);
  if (e >= 0) return dm * pow10(e);
  if (e >= -22) return dm / pow10(-e);
  return dm * pow10(e);
}

// R's %% (floored modulo): the result has the sign of b.
double floorMod(double a, double b) {
  return a - b * std::floor(a / b);
}

// The smallest s >= 0 with q * 10^s an integer (up to 6), and that integer.
std::pair<int, std::int64_t> integerBase(double q) {
  for (int s = 0; s <= 6; ++s) {
    const double v = q * pow10(s);
    const double r = std::round(v);
    if (std::abs(v - r) < 1e-9 * std::max(1.0, v)) return {s, static_cast<std::int64_t>(r)};
  }
  throw std::invalid_argument("extendedTicks: a step base in Q has more than 6 decimals");
}

int decimalDigits(std::int64_t v) {
  v = v < 0 ? -v : v;
  int d = 1;
  while (v >= 10) v /= 10, ++d;
  return d;
}

}  // namespace

namespace extended {

double simplicity(std::size_t qi, std::size_t nq, int j, double lmin, double lmax, double lstep) {
  const double eps = kEps * lstep;
  const double v = ((floorMod(lmin, lstep) < eps || lstep - floorMod(lmin, lstep) < eps) &&
                    lmin <= 0 && lmax >= 0)
                       ? 1.0
                       : 0.0;
  return 1.0 - static_cast<double>(qi) / static_cast<double>(nq - 1) - j + v;
}

double simplicityMax(std::size_t qi, std::size_t nq, int j) {
  return 1.0 - static_cast<double>(qi) / static_cast<double>(nq - 1) - j + 1.0;
}

double coverage(double dmin, double dmax, double lmin, double lmax) {
  const double range = dmax - dmin;
  return 1.0 - 0.5 * ((dmax - lmax) * (dmax - lmax) + (dmin - lmin) * (dmin - lmin)) /
                   ((0.1 * range) * (0.1 * range));
}

double coverageMax(double dmin, double dmax, double span) {
  const double range = dmax - dmin;
  if (span > range) {
    const double half = (span - range) / 2.0;
    return 1.0 - 0.5 * (2.0 * half * half) / ((0.1 * range) * (0.1 * range));
  }
  return 1.0;
}

double density(int k, int m, double dmin, double dmax, double lmin, double lmax) {
  const double r = (k - 1) / (lmax - lmin);
  const double rt = (m - 1) / (std::max(lmax, dmax) - std::min(dmin, lmin));
  return 2.0 - std::max(r / rt, rt / r);
}

double densityMax(int k, int m) {
  return k >= m ? 2.0 - static_cast<double>(k - 1) / static_cast<double>(m - 1) : 1.0;
}

}  // namespace extended

TickSet extendedTicks(double dmin, double dmax, int m, const TickOptions& options) {
  if (!std::isfinite(dmin) || !std::isfinite(dmax))
    throw std::invalid_argument("extendedTicks: the range must be finite");
  if (m < 2) throw std::invalid_argument("extendedTicks: m must be at least 2");
  if (options.Q.size() < 2) throw std::invalid_argument("extendedTicks: Q needs two bases");
  if (dmin > dmax) std::swap(dmin, dmax);

  TickSet out;
  if (!(dmax - dmin > kEps * std::max(std::abs(dmin), std::abs(dmax)))) {
    out.exact = false;
    for (int i = 0; i < m; ++i)
      out.values.push_back(m == 1 ? dmin : dmin + (dmax - dmin) * i / (m - 1));
    out.lmin = dmin;
    out.lmax = dmax;
    out.lstep = m > 1 ? (dmax - dmin) / (m - 1) : 0.0;
    return out;
  }

  const auto& Q = options.Q;
  const auto& w = options.w;
  const std::size_t nq = Q.size();

  struct Best {
    double score = -2.0;
    std::size_t qi = 0;
    int j = 0, k = 0, z = 0;
    double start = 0.0, lmin = 0.0, lmax = 0.0, lstep = 0.0;
  } best;
  bool found = false;
  const double tol = 1e-9 * (dmax - dmin);

  for (int j = 1;; ++j) {
    bool stop = false;
    for (std::size_t qi = 0; qi < nq; ++qi) {
      const double q = Q[qi];
      const double sm = extended::simplicityMax(qi, nq, j);
      if (w[0] * sm + w[1] + w[2] + w[3] < best.score) {
        stop = true;
        break;
      }
      for (int k = 2;; ++k) {
        const double dm = extended::densityMax(k, m);
        if (w[0] * sm + w[1] + w[2] * dm + w[3] < best.score) break;

        const double delta = (dmax - dmin) / (k + 1) / j / q;
        for (int z = static_cast<int>(std::ceil(std::log10(delta)));; ++z) {
          const double step = j * q * pow10(z);
          const double cm = extended::coverageMax(dmin, dmax, step * (k - 1));
          if (w[0] * sm + w[1] * cm + w[2] * dm + w[3] < best.score) break;

          const double min_start = std::floor(dmax / step) * j - (k - 1) * j;
          const double max_start = std::ceil(dmin / step) * j;
          if (min_start > max_start) continue;

          for (double start = min_start; start <= max_start; start += 1.0) {
            const double lmin = start * (step / j);
            const double lmax = lmin + step * (k - 1);
            const double lstep = step;
            const double s = extended::simplicity(qi, nq, j, lmin, lmax, lstep);
            const double c = extended::coverage(dmin, dmax, lmin, lmax);
            const double g = extended::density(k, m, dmin, dmax, lmin, lmax);
            const double l = 1.0;
            const double score = w[0] * s + w[1] * c + w[2] * g + w[3] * l;
            if (score > best.score && (!options.only_loose || (lmin <= dmin && lmax >= dmax)) &&
                (!options.only_inside || (lmin >= dmin - tol && lmax <= dmax + tol))) {
              best = {score, qi, j, k, z, start, lmin, lmax, lstep};
              found = true;
            }
          }
        }
      }
    }
    if (stop) break;
  }
  if (!found && options.only_inside) {
    TickOptions relaxed = options;
    relaxed.only_inside = false;
    return extendedTicks(dmin, dmax, m, relaxed);
  }
  if (!found) throw std::logic_error("extendedTicks: no labelling found");

  out.score = best.score;
  out.lmin = best.lmin;
  out.lmax = best.lmax;
  out.lstep = best.lstep;
  // Tick i = (start + i j) q 10^z; with q = qint 10^-s this is (start + i j) qint 10^(z - s).
  const auto [s, qint] = integerBase(Q[best.qi]);
  const double top = (std::abs(best.start) + best.k * best.j) * static_cast<double>(qint);
  out.exact = top < 9.0e15;
  for (int i = 0; i < best.k; ++i) {
    const double n = best.start + static_cast<double>(i) * best.j;
    if (out.exact) {
      out.mantissas.push_back(static_cast<std::int64_t>(n) * qint);
    } else {
      out.values.push_back(best.lmin + i * best.lstep);
    }
  }
  if (out.exact) {
    out.exp10 = best.z - s;
    // Strip common factors of ten, so that 10 20 30 x 10^-1 is 1 2 3 x 10^0.
    const bool all_zero = std::all_of(out.mantissas.begin(), out.mantissas.end(),
                                      [](std::int64_t v) { return v == 0; });
    if (all_zero) {
      out.exp10 = 0;
    } else {
      while (std::all_of(out.mantissas.begin(), out.mantissas.end(),
                         [](std::int64_t v) { return v % 10 == 0; })) {
        for (auto& v : out.mantissas) v /= 10;
        ++out.exp10;
      }
    }
    for (auto v : out.mantissas) out.values.push_back(decimalValue(v, out.exp10));
  }
  return out;
}

TickSet TickSet::within(double lo, double hi) const {
  if (lo > hi) std::swap(lo, hi);
  const double tol = 1e-9 * std::max(hi - lo, std::abs(hi) * 1e-12);
  TickSet out = *this;
  out.values.clear();
  out.mantissas.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] >= lo - tol && values[i] <= hi + tol) {
      out.values.push_back(values[i]);
      if (exact) out.mantissas.push_back(mantissas[i]);
    }
  }
  return out;
}

TickLabels labelTicks(const TickSet& ticks) {
  TickLabels out;
  if (ticks.values.empty()) return out;
  if (!ticks.exact) {
    // Far from zero relative to the range, or degenerate: general formatting, shortest %g
    // precision that tells the ticks apart.
    for (int p = 3; p <= 17; ++p) {
      out.labels.clear();
      for (double v : ticks.values) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*g", p, v);
        out.labels.push_back(withUnicodeMinus(buf));
      }
      bool distinct = true;
      for (std::size_t i = 1; i < out.labels.size(); ++i)
        distinct = distinct && out.labels[i] != out.labels[i - 1];
      if (distinct) break;
    }
    return out;
  }

  std::int64_t maxabs = 0;
  for (auto v : ticks.mantissas) maxabs = std::max(maxabs, v < 0 ? -v : v);
  int scale = 0;
  if (maxabs != 0) {
    const int magnitude = decimalDigits(maxabs) - 1 + ticks.exp10;  // floor(log10 max|v|)
    const int decimals = std::max(0, -ticks.exp10);
    if (magnitude >= 5 || decimals > 3) scale = magnitude;
  }
  out.scale_exp = scale;
  const int e = ticks.exp10 - scale;  // label = mantissa * 10^e
  for (auto v : ticks.mantissas) out.labels.push_back(formatDecimal(v, e));
  return out;
}

std::string scaleSuffix(int scale_exp) {
  if (scale_exp == 0) return {};
  return "\u00D710" + superscript(scale_exp);
}

}  // namespace spacearm::graphics::plot
