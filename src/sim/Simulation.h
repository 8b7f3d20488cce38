// A run: integrate a plant from its initial state and record the trace at the output interval.
#pragma once

#include <string>

#include "plant/Plant.h"
#include "sim/Run.h"
#include "sim/Trace.h"

namespace spacearm::sim {

// Columns a run adds to the plant's own (e.g. the controller's S, V, gains), from a state
// realized to Acceleration.
class TraceExtension {
 public:
  virtual ~TraceExtension() = default;
  virtual std::vector<std::string> columns() const = 0;
  virtual void append(const SimTK::State& s, std::vector<double>& row) const = 0;
};

// The trace columns for n active joints (joints are numbered from 2, as in the paper).
std::vector<std::string> traceColumns(int active_joints);

// Integrates to settings.duration. Stops at every breakpoint of the plant's drive (where it
// advances the drive's epoch), so no input jumps inside a step, and at every output instant
// (unless the settings interpolate them). A run
// whose state turns non-finite or whose integrator fails ends with ok = false and the trace so far.
// With `extension`, its columns follow the plant's. With `full_rate`, every integrator step is
// recorded too (RunResult::full_rate), so that metrics see the solution, not the output grid.
RunResult simulate(const plant::Plant& plant, const plant::InitialConditions& ic,
                   const RunSettings& settings, const TraceExtension* extension = nullptr,
                   bool full_rate = false);

}  // namespace spacearm::sim
