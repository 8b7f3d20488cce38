// The quantities runs are compared by (comparisonFigure draws them; writeComparisonFigures names
// and captions their files).
#pragma once

#include <string>

#include "graphics/plot/Figure.h"

namespace spacearm::report {

// A comparable trace column: per joint (<stem><k>) or scalar.
struct Quantity {
  std::string stem, name, symbol, unit;
  bool per_joint = true;
  graphics::plot::Scale scale =
      graphics::plot::Scale::Linear;  // V, V_M over decades; their rates signed
};
// The quantity of a column stem, or null.
const Quantity* findQuantity(const std::string& stem);

}  // namespace spacearm::report
