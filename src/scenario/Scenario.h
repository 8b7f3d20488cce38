// What to simulate: the system, the plant, the initial state, the run settings and the inputs.
#pragma once

#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "plant/Plant.h"
#include "sim/Simulation.h"
#include "sim/TorqueProfile.h"

namespace spacearm::scenario {

struct Scenario {
  std::string name;  // the file's `name`, else its stem
  std::string description;
  std::string source;  // where it came from: a path, or "embedded:NAME"
  model::ManipulatorParameters system = model::table4();
  plant::PlantKind plant = plant::PlantKind::FreeFloating;
  plant::InitialConditions initial;
  sim::RunSettings run;
  std::vector<sim::TorqueProfile> torques;  // prescribed torque per active joint (open loop)
};

}  // namespace spacearm::scenario
