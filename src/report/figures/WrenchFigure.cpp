// The external-wrench figure: the components in the inertial frame, one colour per axis.
#include "report/figures/WrenchFigure.h"

#include <stdexcept>
#include <string>

#include "graphics/plot/Color.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureParts.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

namespace po = graphics::plot::okabe_ito;
using graphics::plot::Figure;
using graphics::plot::Panel;

graphics::plot::Figure wrenchFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  if (which != RunFigure::ExternalWrench)
    throw std::invalid_argument("wrenchFigure: not the external-wrench figure");
  const auto& t = trace.column("t");
  Figure f;
  f.title = "External wrench, inertial frame" + runSuffix(info);
  f.width = kHalfSlot;
  f.share_x = true;
  struct Body {
    const char *suffix, *name;
  };
  const graphics::plot::Color colors[] = {po::blue, po::vermillion, po::bluish_green};
  const char* axes[] = {"x", "y", "z"};
  for (const Body body : {Body{"_ee", "end effector"}, Body{"_base", "base"}}) {
    if (trace.indexOf(std::string("F") + body.suffix + "_x") < 0) continue;
    for (const char* v : {"F", "T"}) {
      const bool force = v[0] == 'F';
      // A body pushed without a torque (or twisted without a force) gets no panel of zeros.
      bool acts = false;
      for (int a = 0; a < 3; ++a)
        for (double x : trace.column(std::string(v) + body.suffix + "_" + axes[a]))
          acts = acts || x != 0;
      if (!acts) continue;
      Panel p;
      p.title = std::string(force ? "force" : "torque") + " on the " + body.name +
                (force && body.suffix == std::string("_ee") ? ", at the end-effector point"
                 : force                                    ? ", through its centre of mass"
                                                            : "");
      for (int a = 0; a < 3; ++a)
        p.lines.push_back({std::string(v) + "_" + axes[a], t,
                           trace.column(std::string(v) + body.suffix + "_" + axes[a]), colors[a]});
      p.hlines.push_back({0.0});
      p.y.label = graphics::plot::axisLabel(force ? "force" : "torque", force ? "F" : "T",
                                            force ? "N" : "N m");
      p.height = 170;
      addEventMarkers(p, info, t, f.panels.empty());
      f.panels.push_back(std::move(p));
    }
  }
  if (f.panels.empty() && trace.indexOf("F_ee_x") < 0 && trace.indexOf("F_base_x") < 0)
    throw std::invalid_argument("the external wrench figure: the trace has no column 'F_ee_x'");
  if (f.panels.empty()) {  // every wrench zero: one panel says so
    Panel p;
    p.title = "every external wrench is zero";
    p.lines.push_back({"", t, std::vector<double>(t.size(), 0.0), po::blue});
    p.y.label = graphics::plot::axisLabel("force", "F", "N");
    f.panels.push_back(std::move(p));
  }
  finishTimeFigure(f);
  return f;
}

}  // namespace spacearm::report
