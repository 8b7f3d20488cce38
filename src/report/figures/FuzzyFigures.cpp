// Sampling the scheduler on a grid for the heat maps.
#include "report/figures/FuzzyFigures.h"

#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

graphics::plot::Figure fuzzySurfaceFigure(const control::FuzzySchedulerParameters& p,
                                          FuzzyOutput which, double range, std::size_t cells) {
  const control::FuzzyGainScheduler scheduler(p);
  graphics::plot::HeatMap h;
  h.nx = h.ny = cells;
  h.x0 = h.y0 = -range;
  h.x1 = h.y1 = range;
  for (std::size_t iy = 0; iy < h.ny; ++iy)  // row-major, bottom row first
    for (std::size_t ix = 0; ix < h.nx; ++ix) {
      const double e = h.x0 + (static_cast<double>(ix) + 0.5) * (h.x1 - h.x0) / h.nx;
      const double de = h.y0 + (static_cast<double>(iy) + 0.5) * (h.y1 - h.y0) / h.ny;
      const control::ScheduledGains g = scheduler.evaluate(e, de);
      h.values.push_back(which == FuzzyOutput::KPN   ? g.KPN
                         : which == FuzzyOutput::KDN ? g.KDN
                                                     : g.alpha);
    }
  const char* names[] = {"K\u2032p (Table 1)", "K\u2032d (Table 2)", "\u03b1 (Table 3)"};
  const char* bars[] = {"K\u2032p", "K\u2032d", "\u03b1"};
  const int w = static_cast<int>(which);
  h.colorbar_label = bars[w];
  for (double c : p.error.centres) h.grid_x.push_back(c);
  for (double c : p.error_rate.centres) h.grid_y.push_back(c);
  graphics::plot::Panel panel;
  panel.title = std::string("Fuzzy surface of ") + names[w] +
                (p.clamp_to_universe ? ", inputs clamped to the universe" : ", unclamped");
  panel.x.label = graphics::plot::axisLabel("error", "e", "rad");
  panel.y.label = graphics::plot::axisLabel("error rate", "\u0117", "rad/s");
  panel.x.grid = panel.y.grid = false;
  panel.heatmap = h;
  panel.equal_aspect = true;
  panel.height = 420;
  graphics::plot::Figure fig;
  fig.title =
      std::string("Section 4: ") + names[w] + " over (e, \u0117), rule grid at the term centres";
  fig.width = kHalfSlot;
  fig.panels = {panel};
  return fig;
}

}  // namespace spacearm::report
