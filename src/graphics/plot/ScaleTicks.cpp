// Decade ticks of log and symlog axes, their minor ticks and "10ᵏ" labels.
#include "graphics/plot/ScaleTicks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "graphics/plot/TextFormat.h"

namespace spacearm::graphics::plot {
namespace {

// 10^k as the nearest double: a literal for |k| <= 22, std::pow beyond (labels never show it).
double decade(int k) {
  static constexpr double table[] = {1e-22, 1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14,
                                     1e-13, 1e-12, 1e-11, 1e-10, 1e-9,  1e-8,  1e-7,  1e-6,  1e-5,
                                     1e-4,  1e-3,  1e-2,  1e-1,  1e0,   1e1,   1e2,   1e3,   1e4,
                                     1e5,   1e6,   1e7,   1e8,   1e9,   1e10,  1e11,  1e12,  1e13,
                                     1e14,  1e15,  1e16,  1e17,  1e18,  1e19,  1e20,  1e21,  1e22};
  if (k >= -22 && k <= 22) return table[k + 22];
  return std::pow(10.0, k);
}

// m x 10^k as the nearest double (one correctly rounded operation on exact operands).
double multiple(int m, int k) {
  return k >= 0 ? m * decade(k) : k >= -22 ? m / decade(-k) : m * decade(k);
}

// "Inside [lo, hi]" for values that are rounded powers of ten: each end loosened by a part in
// 10^12 of itself (relative, since a log axis's ends may be decades apart).
bool inside(double v, double lo, double hi) {
  return v >= lo - 1e-12 * std::abs(lo) && v <= hi + 1e-12 * std::abs(hi);
}

// m x 10^k as a label: "10ᵏ" for m = 1, "m" for k = 0, else "m×10ᵏ".
std::string multipleLabel(int m, int k) {
  if (m == 1) return decadeLabel(k);
  if (k == 0) return std::to_string(m);
  return std::to_string(m) + "\u00D7" + decadeLabel(k);
}

// Linear ticks inside [lo, hi], at least two of them (more asked for until there are).
ScaleTicks linearTicks(double lo, double hi) {
  TickOptions inside;
  inside.only_inside = true;
  TickSet t = extendedTicks(lo, hi, 3, inside).within(lo, hi);
  for (int m = 4; t.values.size() < 2 && m <= 9; ++m)
    t = extendedTicks(lo, hi, m, inside).within(lo, hi);
  ScaleTicks out;
  out.labels = labelTicks(t);
  out.major = std::move(t);
  return out;
}

void push(ScaleTicks& out, double v, std::string label) {
  out.major.values.push_back(v);
  out.labels.labels.push_back(std::move(label));
}

void checkStride(int stride, const char* who) {
  if (stride < 1) throw std::invalid_argument(std::string(who) + ": stride must be at least 1");
}

}  // namespace

double symlogLinearWidth(const std::vector<double>& values) {
  constexpr int kDecades = 8;  // of the log part below the largest |v|
  double top = 0.0, bottom = std::numeric_limits<double>::infinity();
  for (double v : values) {
    const double a = std::abs(v);
    if (!std::isfinite(a) || a == 0.0) continue;
    top = std::max(top, a);
    bottom = std::min(bottom, a);
  }
  if (top == 0.0) return 1.0;
  const int from_top = static_cast<int>(std::floor(std::log10(top))) - kDecades;
  return decade(std::max(from_top, static_cast<int>(std::floor(std::log10(bottom)))));
}

std::string decadeLabel(int k) {
  return "10" + superscript(k);
}

ScaleTicks logTicks(double lo, double hi, int stride) {
  checkStride(stride, "logTicks");
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && hi > lo))
    throw std::invalid_argument("logTicks: the range must be positive, finite and increasing");
  ScaleTicks out;
  out.major.exact = false;
  const int k0 = static_cast<int>(std::floor(std::log10(lo))) - 1;
  const int k1 = static_cast<int>(std::ceil(std::log10(hi))) + 1;
  std::vector<int> decades;
  for (int k = k0; k <= k1; ++k)
    if (inside(decade(k), lo, hi)) decades.push_back(k);

  if (decades.size() >= 2) {
    const int top = decades.back();
    for (int k : decades) {
      if ((top - k) % stride == 0)
        push(out, decade(k), decadeLabel(k));
      else
        out.minor.push_back(decade(k));
    }
    if (stride == 1)
      for (int k = k0; k <= k1; ++k)
        for (int m = 2; m <= 9; ++m)
          if (inside(multiple(m, k), lo, hi)) out.minor.push_back(multiple(m, k));
    std::sort(out.minor.begin(), out.minor.end());
    return out;
  }

  // Under about a decade: 1-2-5, else every multiple, else linear ticks.
  for (const std::vector<int>& ms : {std::vector<int>{1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    ScaleTicks t;
    t.major.exact = false;
    for (int k = k0; k <= k1; ++k)
      for (int m = 1; m <= 9; ++m) {
        const double v = multiple(m, k);
        if (!inside(v, lo, hi)) continue;
        if (std::find(ms.begin(), ms.end(), m) != ms.end())
          push(t, v, multipleLabel(m, k));
        else
          t.minor.push_back(v);
      }
    if (t.major.values.size() >= 2) return t;
  }
  return linearTicks(lo, hi);
}

ScaleTicks symlogTicks(double lo, double hi, double c, int stride) {
  checkStride(stride, "symlogTicks");
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo))
    throw std::invalid_argument("symlogTicks: the range must be finite and increasing");
  if (!(std::isfinite(c) && c > 0.0))
    throw std::invalid_argument("symlogTicks: the linear width must be positive");
  ScaleTicks out;
  out.major.exact = false;
  const double reach = std::max(std::abs(lo), std::abs(hi));
  const int kmin = static_cast<int>(std::ceil(std::log10(c) - 1e-12));
  const int kmax = reach >= c ? static_cast<int>(std::floor(std::log10(reach) + 1e-12)) : kmin - 1;
  // The largest decade inside on either side: strides count down from it.
  int top = kmin - 1;
  for (int k = kmin; k <= kmax; ++k)
    if (inside(decade(k), lo, hi) || inside(-decade(k), lo, hi)) top = k;

  for (int k = kmax; k >= kmin; --k) {
    const double v = -decade(k);
    if (!inside(v, lo, hi)) continue;
    if ((top - k) % stride == 0)
      push(out, v, std::string(kMinus) + decadeLabel(k));
    else
      out.minor.push_back(v);
  }
  if (inside(0.0, lo, hi)) push(out, 0.0, "0");
  for (int k = kmin; k <= kmax; ++k) {
    const double v = decade(k);
    if (!inside(v, lo, hi)) continue;
    if ((top - k) % stride == 0)
      push(out, v, decadeLabel(k));
    else
      out.minor.push_back(v);
  }
  if (out.major.values.size() < 2) return linearTicks(lo, hi);
  if (stride == 1)
    for (int k = kmin; k <= kmax; ++k)
      for (int m = 2; m <= 9; ++m)
        for (double v : {-multiple(m, k), multiple(m, k)})
          if (inside(v, lo, hi) && std::abs(v) > c) out.minor.push_back(v);
  std::sort(out.minor.begin(), out.minor.end());
  return out;
}

}  // namespace spacearm::graphics::plot
