// One interface over the integrators a run can step with: Simbody's own and spacearm's DOP853.
#pragma once

#include <SimTKsimbody.h>

#include <functional>
#include <memory>

#include "sim/Run.h"

namespace spacearm::sim {

// Advances a system's state with error control. The state is always realized to Velocity at
// least, and every step ends on the unit quaternion (the trees' one constraint).
class Stepper {
 public:
  virtual ~Stepper() = default;
  // Steps toward min(report, limit) and lands on it exactly, never past it; returns after each
  // step when made with `every_step`, and after at most 1000 steps in any case (so that the
  // caller can check its work limits). False when it only started and did not advance.
  virtual bool stepTo(double report, double limit) = 0;
  virtual const SimTK::State& state() const = 0;
  // For changes to the state's discrete inputs at its time; restart() must follow.
  virtual SimTK::State& updState() = 0;
  // Starts afresh from the current state (after an input jump: no history across it).
  virtual void restart() = 0;
  virtual long steps() const = 0;
  // Whether interpolate() gives states inside the last step (the stepper's own interpolant, of
  // its order); the caller interpolates otherwise.
  virtual bool interpolates() const { return false; }
  // The state at t inside the last step, into `out` (its time and y; the rest is the caller's),
  // projected and realized to Velocity. Valid until the next stepTo or restart.
  virtual void interpolate(double /*t*/, SimTK::State& /*out*/) {}
};

// Puts a state's configuration back on its constraints (the base's unit quaternion).
using Projection = std::function<void(SimTK::State&)>;

// The stepper of the settings' method, started from s0.
std::unique_ptr<Stepper> makeStepper(const SimTK::MultibodySystem& system,
                                     const IntegratorSettings& settings, bool every_step,
                                     Projection project, const SimTK::State& s0);

}  // namespace spacearm::sim
