// DOP853 on systems with closed-form motions (a harmonic oscillator, a body spinning about a
// principal axis), its error control and interpolant, and the verification runs it now makes.
#include "sim/Dop853Stepper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "sim/RunHelpers.h"

namespace spacearm::sim {
namespace {

using namespace SimTK;

// A 2 kg block on a slider against a 50 N/m spring: x(t) = x0 cos(5 t).
struct Oscillator {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  MobilizedBody::Slider block;
  Oscillator() : block(matter.Ground(), Body::Rigid(MassProperties(2, Vec3(0), Inertia(1)))) {
    Force::MobilityLinearSpring(forces, block, MobilizerUIndex(0), 50, 0);
    system.realizeTopology();
  }
  // At rest at x0 = 0.3 m.
  State released() const {
    State s = system.getDefaultState();
    block.setOneQ(s, 0, 0.3);
    return s;
  }
};

IntegratorSettings tolerance(double accuracy) {
  IntegratorSettings is;
  is.method = IntegratorMethod::Dop853;
  is.accuracy = accuracy;
  return is;
}

// The largest |x - 0.3 cos 5t| over 40 s at one-second reports, and the steps taken.
std::pair<double, long> oscillatorError(double accuracy) {
  Oscillator o;
  const State s = o.released();
  Dop853Stepper stepper(
      o.system, tolerance(accuracy), false, [](State&) {}, s);
  double worst = 0;
  for (int k = 1; k <= 40; ++k) {
    stepper.stepTo(k, 40);
    EXPECT_EQ(stepper.state().getTime(), k);  // landed on exactly
    worst = std::max(worst, std::abs(o.block.getOneQ(stepper.state(), 0) - 0.3 * std::cos(5 * k)));
  }
  return {worst, stepper.steps()};
}

TEST(Dop853Stepper, FollowsTheOscillatorsClosedForm) {
  const auto [loose, loose_steps] = oscillatorError(1e-8);
  const auto [tight, tight_steps] = oscillatorError(1e-12);
  EXPECT_LT(tight, 1e-10);
  EXPECT_LT(loose, 1e-6);
  // The error control at work: a tighter accuracy takes more steps and errs less, by about the
  // ratio an 8th-order method gives (10^(4/8) = 3.2 times the steps).
  EXPECT_GT(tight_steps, 2 * loose_steps);
  EXPECT_LT(tight, loose / 100);
}

// A free body spinning at 3 rad/s about its z axis, a principal axis: its attitude is a rotation
// by 3t about z, and the quaternion stays on the unit sphere (the projection after each step).
TEST(Dop853Stepper, SpinsABodyAboutAPrincipalAxis) {
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  MobilizedBody::Free body(matter.Ground(),
                           Body::Rigid(MassProperties(5, Vec3(0), Inertia(1, 2, 3))));
  system.realizeTopology();
  State s = system.getDefaultState();
  body.setUToFitAngularVelocity(s, Vec3(0, 0, 3));
  auto unit = [&body](State& st) {
    Vec4 q = body.getQ(st).getSubVec<4>(0);
    body.setQToFitRotation(st, Rotation(Quaternion(q / q.norm())));
  };
  Dop853Stepper stepper(system, tolerance(1e-12), false, unit, s);
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.1 * k;
    stepper.stepTo(t, 10);
    const Quaternion got = body.getBodyRotation(stepper.state()).convertRotationToQuaternion();
    const Vec4 want(std::cos(1.5 * t), 0, 0, std::sin(1.5 * t));
    const double sign = got[0] * want[0] + got[3] * want[3] < 0 ? -1 : 1;
    EXPECT_LT((sign * Vec4(got) - want).norm(), 1e-10) << "t = " << t;
    EXPECT_NEAR(body.getQ(stepper.state()).getSubVec<4>(0).norm(), 1, 1e-14);
  }
}

// Inside each step its 7th-order interpolant, against the closed form at 0.01 s rows.
TEST(Dop853Stepper, InterpolatesInsideItsSteps) {
  Oscillator o;
  const State s = o.released();
  Dop853Stepper stepper(
      o.system, tolerance(1e-12), true, [](State&) {}, s);
  State between = s;
  double worst = 0, t = 0;
  int rows = 0;
  for (int k = 1; k <= 1000; ++k) {
    const double row = 0.01 * k;
    while (t < row) {
      stepper.stepTo(10, 10);
      t = stepper.state().getTime();
    }
    if (t == row) continue;
    stepper.interpolate(row, between);
    EXPECT_EQ(between.getTime(), row);
    worst = std::max(worst, std::abs(o.block.getOneQ(between, 0) - 0.3 * std::cos(5 * row)));
    ++rows;
  }
  EXPECT_GT(rows, 900);  // most rows fall inside steps: the steps are longer than 0.01 s
  EXPECT_LT(stepper.steps(), 500);
  EXPECT_LT(worst, 1e-10);
}

TEST(Dop853Stepper, ReturnsAfterEveryStepWhenAskedTo) {
  Oscillator o;
  const State s = o.released();
  Dop853Stepper stepper(
      o.system, tolerance(1e-10), true, [](State&) {}, s);
  double t = 0;
  while (t < 4) {
    stepper.stepTo(4, 4);
    EXPECT_GT(stepper.state().getTime(), t);
    t = stepper.state().getTime();
  }
  EXPECT_EQ(t, 4);
  EXPECT_GT(stepper.steps(), 4);
}

// The embedded verification run as the report makes it (DOP853 at 1e-12 landing on every 0.01 s
// row) against itself at a quarter of the step (a converged solution), beside RK-Merson at the
// same accuracy, as the run was made before: DOP853 is the closer, in fewer steps. Its own
// interpolant's rows instead, at the same accuracy, take 5 times fewer steps but err 30 times
// more: the step the error control allows is longer than the rows.
TEST(Dop853Stepper, TheVerificationRunIsCloserToConvergedThanRkMerson) {
  auto run = [](IntegratorMethod m, double max_step, bool interpolate) {
    scenario::Scenario sc = scenario::embeddedScenario("open-loop-sinusoid-free-floating");
    EXPECT_EQ(sc.run.integrator.method, IntegratorMethod::Dop853);
    EXPECT_FALSE(sc.run.integrator.interpolate_output);
    sc.run.integrator.method = m;
    sc.run.integrator.max_step = max_step;
    sc.run.integrator.interpolate_output = interpolate;
    const RunResult r = scenario::runScenario(sc);
    EXPECT_TRUE(r.ok) << r.failure;
    return r;
  };
  const RunResult converged = run(IntegratorMethod::Dop853, 0.0025, false);
  const RunResult dop853 = run(IntegratorMethod::Dop853, 0, false);
  const RunResult interpolated = run(IntegratorMethod::Dop853, 0, true);
  const RunResult merson = run(IntegratorMethod::RungeKuttaMerson, 0, false);
  auto error = [&converged](const RunResult& r) {
    double e = 0;
    for (const char* c : {"q2", "q3", "base_qz", "ee_x", "ee_y"})
      e = std::max(e, testing::maxAbsDifference(r.trace, converged.trace, c));
    return e;
  };
  EXPECT_LT(error(dop853), 1e-9);
  EXPECT_LT(error(dop853), error(merson) / 10);
  EXPECT_LT(dop853.steps, merson.steps / 4);
  EXPECT_LT(interpolated.steps, dop853.steps / 4);
  EXPECT_GT(error(interpolated), 10 * error(dop853));
}

}  // namespace
}  // namespace spacearm::sim
