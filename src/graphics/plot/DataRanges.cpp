// Automatic and explicit axis ranges with their margins, and heat maps' colour ranges.
#include "graphics/plot/DataRanges.h"

#include <algorithm>
#include <stdexcept>

namespace spacearm::graphics::plot {

void checkFigure(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("figure: " + what);
}

std::pair<double, double> resolveRange(DataRange r, const Axis& axis, const AxisScale& scale,
                                       double margin_lo, double margin_hi) {
  const bool linear = scale.kind == Scale::Linear;
  double lo = r.empty() ? 0.0 : r.lo;
  double hi = r.empty() ? 1.0 : r.hi;
  if (r.empty() && scale.kind == Scale::SymLog) lo = -1.0;  // [-c, c]
  if (axis.include_zero && linear && !r.empty()) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  if (axis.min) lo = scale.forward(*axis.min);
  if (axis.max) hi = scale.forward(*axis.max);
  if (axis.min && axis.max) checkFigure(hi > lo, "axis max must be above axis min");
  if (hi < lo) {  // one explicit limit beyond all data
    const double d = linear ? std::max(1.0, std::abs(axis.min ? lo : hi) * 0.1) : 1.0;
    if (axis.min) hi = lo + d;
    if (axis.max) lo = hi - d;
  }
  const double size = std::max({1e-300, std::abs(lo), std::abs(hi)});
  if (hi - lo <= 1e-12 * size) {  // one value: a tenth of it (linear) or a decade either side
    const double d = !linear ? 1.0 : (lo == 0.0) ? 1.0 : std::abs(lo) * 0.1;
    if (!axis.min) lo -= d;
    if (!axis.max) hi += d;
  }
  const double span = hi - lo;
  if (!axis.min) lo -= margin_lo * span;
  if (!axis.max) hi += margin_hi * span;
  if (linear) return {lo, hi};
  return {axis.min ? *axis.min : scale.inverse(lo), axis.max ? *axis.max : scale.inverse(hi)};
}

std::pair<double, double> colorRange(const HeatMap& h) {
  DataRange r;
  for (double v : h.values) r.add(v);
  double lo = h.vmin ? *h.vmin : (r.empty() ? 0.0 : r.lo);
  double hi = h.vmax ? *h.vmax : (r.empty() ? 1.0 : r.hi);
  checkFigure(std::isfinite(lo) && std::isfinite(hi), "heat map vmin/vmax must be finite");
  if (h.vmin && h.vmax) checkFigure(hi > lo, "heat map vmax must be above vmin");
  if (hi <= lo) {
    const double d = lo == 0.0 ? 0.5 : std::abs(lo) * 0.05;
    if (!h.vmin) lo -= d;
    if (!h.vmax || hi <= lo) hi = lo + 2 * d;
  }
  return {lo, hi};
}

}  // namespace spacearm::graphics::plot
