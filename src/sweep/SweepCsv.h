// The runs table as CSV: the database's columns in its order, one row per controller and run.
#pragma once

#include <string>

#include "sweep/SweepDatabase.h"

namespace spacearm::sweep {

// Header and rows in SweepData's order; numbers in the shortest form that reads back exactly,
// NULL as an empty field; text fields through base::spreadsheetSafe (no cell a spreadsheet runs
// as a formula), then quoted when they hold a comma, quote or line break.
// Without wall times the last column (wall_s, not reproducible) is left out.
std::string runsCsv(const SweepData& data, bool with_wall_times = true);

}  // namespace spacearm::sweep
