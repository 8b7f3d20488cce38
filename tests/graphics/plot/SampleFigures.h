// Sample figures of each kind, from made-up but paper-like signals, for tests and for looking.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "graphics/plot/Figure.h"

namespace spacearm::graphics::plot::samples {

Figure trajectory();       // two panels sharing t: desired vs actual pulse, markers (Fig. 9, 15)
Figure slidingSurface();   // S with the boundary layer ±δ shaded (Fig. 12)
Figure lyapunovRate();     // dV/dt with the intervals where it is positive (Fig. 14)
Figure fuzzySurface();     // heat map over (e, de) with the rule grid and a phase path
Figure comparison();       // grouped bars of a metric over cases and controllers
Figure endEffectorPath();  // a path in the plane with points (scatter)
Figure smallValues();      // an axis that needs a ×10ⁿ factor (V of order 1e-4)

// All of them with a file stem each.
std::vector<std::pair<std::string, Figure>> all();

}  // namespace spacearm::graphics::plot::samples
