// What a case simulated, as tables for its page: the resolved scenario, every value with its unit.
#pragma once

#include <string>

#include "model/ManipulatorParameters.h"
#include "report/pages/SectionViews.h"
#include "scenario/Scenario.h"

namespace spacearm::report {

// The system's bodies (base first): mass, inertia tensor, L, R and joint axis, with units.
TableView bodiesTable(const std::string& title, const model::ManipulatorParameters& p);
// The DEM of the system by Eq. (11) (model::mapToDem): W, l_c, m', I' of each link.
TableView demTable(const std::string& title, const model::ManipulatorParameters& p);

// The case page's "Scenario" section: the link to the resolved scenario file, one line
// ("free-floating plant, 3 active joints, 1 s, controllers pid, ctc") and its tables:
// the run settings (plant, duration, integrator, initial state), the bodies, the DEM, then for
// closed loop the control constants of the listed laws, references, disturbances and the
// controller's estimate, for open loop the prescribed torques.
ScenarioSectionView scenarioSection(const scenario::Scenario& sc, const std::string& toml_link);

}  // namespace spacearm::report
