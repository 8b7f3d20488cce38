// The fuzzy scheduler's surfaces K'_p, K'_d, alpha over (e, de), as heat maps with the rule grid.
#pragma once

#include <vector>

#include "control/FuzzyGainScheduler.h"
#include "graphics/plot/Figure.h"

namespace spacearm::report {

enum class FuzzyOutput { KPN, KDN, Alpha };

// Over [-range, range]^2 (default a little past the universe, to show the clamping), with the
// rule grid (the term centres) drawn over it.
graphics::plot::Figure fuzzySurfaceFigure(const control::FuzzySchedulerParameters& p,
                                          FuzzyOutput which, double range = 1.2,
                                          std::size_t cells = 121);

}  // namespace spacearm::report
