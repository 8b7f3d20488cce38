// Dormand and Prince's explicit Runge-Kutta method of order 8 with embedded 5th- and 3rd-order
// error estimates (DOP853), stepping a Simbody system: the open-loop runs' integrator.
#pragma once

#include <array>
#include <vector>

#include "sim/Stepper.h"

namespace spacearm::sim {

// At the accuracies the verification runs need (1e-11, 1e-12), an 8th-order method takes far
// fewer derivative evaluations than Simbody's 4th-order RK-Merson (docs/integrator.md). The error
// of a step is the embedded estimate of Hairer, Norsett and Wanner (Solving Ordinary Differential
// Equations I, 2nd ed., section II.10), each component scaled by accuracy * max(1, |y|) and the
// components' root mean square held at 1.
class Dop853Stepper final : public Stepper {
 public:
  Dop853Stepper(const SimTK::System& system, const IntegratorSettings& settings, bool every_step,
                Projection project, const SimTK::State& s0);

  bool stepTo(double report, double limit) override;
  const SimTK::State& state() const override { return state_; }
  SimTK::State& updState() override { return state_; }
  void restart() override;
  long steps() const override { return steps_; }
  bool interpolates() const override { return true; }
  // Hairer's 7th-order continuous extension of the last step (three more evaluations, made once
  // per step at its first use).
  void interpolate(double t, SimTK::State& out) override;

 private:
  static constexpr int kStages = 12;
  // One step of size h from the current state; true (and the state advanced) when accepted.
  bool attempt(double h, bool lands, double target);
  // The error of the step just computed into ynew_, in units of the tolerance.
  double errorOfStep(double h) const;
  // stage_y_ = y0 + h sum_j a[j] k_[j] over the first `stages` slopes: a stage's input.
  void stageInput(const std::vector<double>& y0, double h, const double* a, int stages);
  // dy/dt at (t, y), evaluated in the scratch state.
  void derivative(double t, const std::vector<double>& y, std::vector<double>& dydt);
  double initialStep(double target);
  void takeDerivativeOfState(std::vector<double>& dydt);
  void makeDenseOutput();

  const SimTK::System& system_;
  const double accuracy_, max_step_;
  const bool every_step_;
  const Projection project_;
  SimTK::State state_, scratch_;
  std::vector<double> y_, ynew_, stage_y_;
  // k_[0]: dy/dt at the step's start; 1-11 its stages; 12: dy/dt at its end (the next step's
  // k_[0] once it starts); 13-15 the dense output's.
  std::array<std::vector<double>, 16> k_;
  std::array<std::vector<double>, 7> dense_;  // the interpolant's coefficients, last step
  std::vector<double> y_old_;
  double t_old_ = 0, h_old_ = 0;
  bool stepped_ = false;  // k_[12] holds the end of a step taken (not yet moved to k_[0])
  bool dense_ready_ = false;
  double h_ = 0;  // the next step's size, 0 until the first step is chosen
  bool rejected_ = false;
  long steps_ = 0;
};

}  // namespace spacearm::sim
