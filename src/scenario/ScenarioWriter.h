// A scenario written back as TOML, resolved: every default written out, read back to the same case.
#pragma once

#include <string>

#include "scenario/Scenario.h"

namespace spacearm::scenario {

// The scenario as a TOML file that the loader reads back to the same scenario (every number in
// its shortest form that reads back to the same double): the system's bodies one by one (also
// when the file gave them another way), the integrator, every control constant, the references,
// disturbances, prescribed torques and the controller's own model. Keys that have no effect in
// the scenario's mode (see the loader) are left out, as the loader would refuse them.
// With `say_origins` (`spacearm show`), a reference whose start the file did not give says in a
// comment where it came from (the joint's [initial] q); a case folder's copy goes without.
std::string resolvedScenarioToml(const Scenario& sc, bool say_origins = false);

}  // namespace spacearm::scenario
