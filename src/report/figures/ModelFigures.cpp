// Differences between the two plants, and drifts of conserved quantities, as figures.
#include "report/figures/ModelFigures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "graphics/plot/TextFormat.h"
#include "model/JointNumbering.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

namespace {

int jointCount(const sim::Trace& t) {
  int n = 0;
  while (t.indexOf("q" + model::jointLabel(n)) >= 0) ++n;
  return n;
}

// The panel's lines, given in the unprefixed unit, rewritten in the SI prefix their largest
// magnitude reads best in (so that a drift of 7e-15 m reads 7 fm, not 0.007 pm); its y label is
// `quantity` with that prefixed unit. `fallback_exp10`: the prefix of lines that are all zero.
void inPrefixedUnit(graphics::plot::Panel& p, const std::string& quantity, const std::string& unit,
                    int fallback_exp10) {
  double largest = 0;
  for (const auto& line : p.lines)
    for (const double v : line.y)
      if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  const graphics::plot::SiPrefix si = graphics::plot::siPrefixFor(largest, fallback_exp10);
  for (auto& line : p.lines)
    for (double& v : line.y) v *= si.factor;
  p.y.label = quantity + " (" + std::string(si.prefix) + unit + ")";
}

// A norm's axis takes 0 in: read from a floor of its own it would suggest an offset (ticks of
// 10, 40, 70 for a drift between 8 and 157 am).
void fromZero(graphics::plot::Panel& p) {
  p.y.include_zero = true;
}

graphics::plot::Panel timePanel(const std::string& title, const std::string& y_label) {
  graphics::plot::Panel p;
  p.title = title;
  p.x.label = graphics::plot::axisLabel("time", "t", "s");
  p.y.label = y_label;
  p.height = 200;
  return p;
}

}  // namespace

graphics::plot::Figure equivalenceFigure(const sim::Trace& ff, const sim::Trace& dem,
                                         const std::string& case_name) {
  if (ff.rowCount() != dem.rowCount())
    throw std::invalid_argument("equivalenceFigure: the two traces differ in length");
  const auto& t = ff.column("t");
  graphics::plot::Figure fig;
  fig.width = kHalfSlot;
  fig.title = "DEM equivalence: free-floating system vs its DEM, same torques — " + case_name;
  fig.share_x = true;
  graphics::plot::Panel q = timePanel("joint angle difference (the tests' bound: 10 nrad)", "");
  for (int k = 0; k < jointCount(ff); ++k) {
    const std::string c = "q" + model::jointLabel(k);
    std::vector<double> d(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) d[i] = std::abs(ff.column(c)[i] - dem.column(c)[i]);
    q.lines.push_back({"|Δq" + graphics::plot::subscript(model::jointNumber(k)) + "|", t, d});
  }
  inPrefixedUnit(q, "|Δq|", "rad", -9);
  fromZero(q);
  graphics::plot::Panel e = timePanel("end-effector distance", "");
  std::vector<double> d(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    double s = 0;
    for (const char* c : {"ee_x", "ee_y", "ee_z"})
      s += std::pow(ff.column(c)[i] - dem.column(c)[i], 2);
    d[i] = std::sqrt(s);
  }
  e.lines.push_back({"|Δp_E|", t, d});
  inPrefixedUnit(e, "|Δp_E|", "m", -9);
  fromZero(e);
  fig.panels = {q, e};
  return fig;
}

graphics::plot::Figure conservationFigure(const sim::Trace& ff, const std::string& case_name,
                                          bool torque_free) {
  const auto& t = ff.column("t");
  graphics::plot::Figure fig;
  fig.width = kHalfSlot;
  fig.title = "Conservation on the free-floating plant — " + case_name;
  fig.share_x = true;
  graphics::plot::Panel c0 = timePanel("centre of mass C0", "");
  std::vector<double> drift(t.size()), dL(t.size()), dT(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    double s = 0, l = 0;
    for (const char* c : {"com_x", "com_y", "com_z"}) s += std::pow(ff.column(c)[i], 2);
    for (const char* c : {"L_x", "L_y", "L_z"}) l += std::pow(ff.column(c)[i] - ff.column(c)[0], 2);
    drift[i] = std::sqrt(s);
    dL[i] = std::sqrt(l);
    dT[i] = ff.column("ke")[i] - ff.column("ke")[0];
  }
  c0.lines.push_back({"|p_C0|", t, drift});
  inPrefixedUnit(c0, "|p_C0|", "m", -12);
  fromZero(c0);
  graphics::plot::Panel L = timePanel("angular momentum about C0", "");
  L.lines.push_back({"|L − L(0)|", t, dL});
  inPrefixedUnit(L, "|L − L(0)|", "N m s", -12);
  fromZero(L);
  fig.panels = {c0, L};
  if (torque_free) {
    graphics::plot::Panel T = timePanel("kinetic energy (no torque)", "");
    T.lines.push_back({"T − T(0)", t, dT});
    inPrefixedUnit(T, "T − T(0)", "J", -12);
    fig.panels.push_back(T);
  }
  return fig;
}

}  // namespace spacearm::report
