// Runs a scenario: for each of its controllers, builds the plant and drive, simulates, measures.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/Scenario.h"
#include "sim/Run.h"
#include "sim/RunMetrics.h"
#include "sim/RunVerdict.h"

namespace spacearm::scenario {

struct ControllerRun {
  control::ControllerKind controller = control::ControllerKind::OpenLoop;
  sim::RunResult result;  // trace at the output instants (+ full rate, closed loop)
  std::optional<sim::RunMetrics> metrics;  // closed loop only
  sim::RunVerdict verdict;                 // open loop, failed, or judged (docs/metrics.md)
};

// One controller of the scenario's list (it must be in the list or be open-loop). Never
// throws: whatever stops the run is its `failure`.
ControllerRun runController(const Scenario& sc, control::ControllerKind controller);

// The open-loop run of a scenario (prescribed torques): what the verification cases are.
sim::RunResult runScenario(const Scenario& sc);

// The limits in force per active joint (empty when no joint has one): the model's, with the
// effort replaced by [control] torque_limit where that is given.
std::vector<model::JointLimits> jointLimits(const Scenario& sc);

// The disturbance onset (the earliest disturbance start), if any.
std::optional<double> disturbanceOnset(const Scenario& sc);

// How a run of the scenario mobilizes the base: planar when the arm moves in a plane
// (model::movesInAPlane) and nothing takes it out of it (the initial base attitude and angular
// velocity about z only, every external wrench's force in the plane and its torque about z);
// spatial otherwise. The same motion either way (tests/scenario/BaseMotionTest.cpp), the planar
// one in fewer numbers.
plant::BaseMotion baseMotionFor(const Scenario& sc);

}  // namespace spacearm::scenario
