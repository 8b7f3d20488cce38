// Simbody's integrators behind the Stepper interface, and the choice of stepper by method.
#include "sim/Stepper.h"

#include "sim/Dop853Stepper.h"

namespace spacearm::sim {

using namespace SimTK;

namespace {

std::unique_ptr<Integrator> makeIntegrator(IntegratorMethod m, const MultibodySystem& system) {
  switch (m) {
    case IntegratorMethod::RungeKuttaMerson:
      return std::make_unique<RungeKuttaMersonIntegrator>(system);
    case IntegratorMethod::RungeKuttaFeldberg:
      return std::make_unique<RungeKuttaFeldbergIntegrator>(system);
    case IntegratorMethod::RungeKutta3:
      return std::make_unique<RungeKutta3Integrator>(system);
    case IntegratorMethod::CPodes:
      return std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
    case IntegratorMethod::Verlet:
      return std::make_unique<VerletIntegrator>(system);
    case IntegratorMethod::Dop853:
      break;
  }
  return nullptr;
}

// Simbody projects onto the constraints itself, to the settings' constraint tolerance.
class SimbodyStepper final : public Stepper {
 public:
  SimbodyStepper(const MultibodySystem& system, const IntegratorSettings& is, bool every_step,
                 const State& s0)
      : integ_(makeIntegrator(is.method, system)) {
    integ_->setAccuracy(is.accuracy);
    integ_->setConstraintTolerance(is.constraint_tolerance);
    if (is.max_step > 0) integ_->setMaximumStepSize(is.max_step);
    // Every stop is landed on exactly; interpolated output rows are made by the caller, between
    // steps, from y and dy/dt at both ends (Simbody's own interpolation copies a whole State per
    // row).
    integ_->setAllowInterpolation(false);
    integ_->setInternalStepLimit(1000);
    integ_->setReturnEveryInternalStep(every_step);
    integ_->initialize(s0);
  }

  bool stepTo(double report, double limit) override {
    return integ_->stepTo(report, limit) != Integrator::StartOfContinuousInterval;
  }
  const State& state() const override { return integ_->getState(); }
  State& updState() override { return integ_->updAdvancedState(); }
  void restart() override { integ_->reinitialize(Stage::Dynamics, false); }
  long steps() const override { return integ_->getNumStepsTaken(); }

 private:
  std::unique_ptr<Integrator> integ_;
};

}  // namespace

std::unique_ptr<Stepper> makeStepper(const MultibodySystem& system,
                                     const IntegratorSettings& settings, bool every_step,
                                     Projection project, const State& s0) {
  std::unique_ptr<Stepper> stepper;
  if (settings.method == IntegratorMethod::Dop853)
    stepper = std::make_unique<Dop853Stepper>(system, settings, every_step, std::move(project), s0);
  else
    stepper = std::make_unique<SimbodyStepper>(system, settings, every_step, s0);
  system.realize(stepper->state(), Stage::Velocity);
  return stepper;
}

}  // namespace spacearm::sim
