// What a case simulated, as tables for its page: the resolved scenario, every value with its unit.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/ManipulatorParameters.h"
#include "scenario/Scenario.h"

namespace spacearm::report {

// A table of a page: {"title": text, "headers": [text], "rows": [{"cells": [value]}]}.
// The system's bodies (base first): mass, inertia tensor, L, R and joint axis, with units.
nlohmann::json bodiesTable(const std::string& title, const model::ManipulatorParameters& p);
// The DEM of the system by Eq. (11) (model::mapToDem): W, l_c, m', I' of each link.
nlohmann::json demTable(const std::string& title, const model::ManipulatorParameters& p);

// The case page's "Scenario" section: {"toml": link to the resolved scenario file, "summary":
// one line ("free-floating plant, 3 active joints, 1 s, controllers pid, ctc"), "tables": [table]}:
// the run settings (plant, duration, integrator, initial state), the bodies, the DEM, then for
// closed loop the control constants of the listed laws, references, disturbances and the
// controller's estimate, for open loop the prescribed torques.
nlohmann::json scenarioSection(const scenario::Scenario& sc, const std::string& toml_link);

}  // namespace spacearm::report
