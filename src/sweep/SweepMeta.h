// The meta table of a sweep: what was swept (the scenario by name, source and hash, the
// settings) and by which program, as `spacearm sweep` and the report write it.
#pragma once

#include <string>
#include <vector>

#include "scenario/Scenario.h"
#include "scenario/SweepSettings.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::sweep {

// `scenario_text` is the file's text (hashed); `shard` "all" or "K/N".
sweep::SweepMeta sweepMeta(const scenario::Scenario& sc, const std::string& scenario_text,
                           const scenario::SweepSettings& s,
                           const std::vector<std::string>& controllers, const std::string& shard);

}  // namespace spacearm::sweep
