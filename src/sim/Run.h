// What a run is given (its length, trace grid and integrator) and what it gives back, without
// Simbody.
#pragma once

#include <functional>
#include <string>

#include "sim/Trace.h"

namespace spacearm::sim {

// Simbody's integrators, and Dop853: spacearm's own explicit 8th-order Runge-Kutta (Dormand and
// Prince), for tight accuracies on motions that are not stiff.
enum class IntegratorMethod {
  RungeKuttaMerson,
  RungeKuttaFeldberg,
  RungeKutta3,
  CPodes,
  Verlet,
  Dop853
};

struct IntegratorSettings {
  // What a file that gives a method or an accuracy, and not the other, keeps. Files that give
  // neither get settings chosen for their runs (DOP853 at 1e-12 for open-loop runs, CPodes for
  // closed loops; docs/integrator.md).
  IntegratorMethod method = IntegratorMethod::RungeKuttaMerson;
  double accuracy = 1e-12;
  double constraint_tolerance = 1e-12;  // the Free and Ball mobilizers' quaternion norm
  double max_step = 0;                  // s; 0: no limit
  // Output rows between breakpoints interpolated from the steps around them (Simbody's cubic
  // Hermite, then projected) instead of steps that land on them: the step size is the error
  // control's own, ~1/3 fewer steps on the paper's cases at a 0.02 s trace. Breakpoints and the
  // end are landed on either way, and full-rate records are always the integrator's own steps.
  bool interpolate_output = false;
  // A run that needs more steps than this fails (the paper's cases take at most ~12k): a bound
  // on the work and on the full-rate record's memory.
  long max_steps = 1000000;
};

struct RunSettings {
  double duration = 20;           // s
  double output_interval = 0.01;  // s
  IntegratorSettings integrator;
  double max_wall_seconds = 0;  // a run still going after this wall time fails; 0: no limit
  // Called now and then (at most every ~0.2 s of wall time) with the simulated time reached.
  std::function<void(double t)> progress;
};

struct RunResult {
  Trace trace;      // at the output instants
  Trace full_rate;  // at every integrator step (when asked for): what metrics are computed on
  bool ok = true;
  std::string failure;  // why the run stopped early, when !ok
  int steps = 0;        // integrator steps taken
};

std::string toString(IntegratorMethod m);
// "rk-merson, rk-feldberg, ...": every method's name, for messages.
std::string integratorMethodNames();
bool parseIntegratorMethod(const std::string& name, IntegratorMethod& out);

}  // namespace spacearm::sim
