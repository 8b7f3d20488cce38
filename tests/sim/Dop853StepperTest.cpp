// DOP853 on systems with closed-form motions (a harmonic oscillator, a body spinning about a
// principal axis), its error control, and the verification runs it now makes.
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
  State s = o.system.getDefaultState();
  o.block.setOneQ(s, 0, 0.3);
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

TEST(Dop853Stepper, ReturnsAfterEveryStepWhenAskedTo) {
  Oscillator o;
  State s = o.system.getDefaultState();
  o.block.setOneQ(s, 0, 0.3);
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

// The embedded verification pair under DOP853 at 1e-12 against itself at a quarter of the step
// (a converged solution), beside RK-Merson at the same accuracy: DOP853 is the closer.
TEST(Dop853Stepper, TheVerificationRunIsCloserToConvergedThanRkMerson) {
  auto run = [](IntegratorMethod m, double max_step) {
    scenario::Scenario sc = scenario::embeddedScenario("open-loop-sinusoid-free-floating");
    sc.run.duration = 8;
    sc.run.integrator.method = m;
    sc.run.integrator.max_step = max_step;
    const RunResult r = scenario::runScenario(sc);
    EXPECT_TRUE(r.ok) << r.failure;
    return r;
  };
  const RunResult converged = run(IntegratorMethod::Dop853, 0.0025);
  const RunResult dop853 = run(IntegratorMethod::Dop853, 0);
  const RunResult merson = run(IntegratorMethod::RungeKuttaMerson, 0);
  double e_dop = 0, e_merson = 0;
  for (const char* c : {"q2", "q3", "base_qz", "ee_x", "ee_y"}) {
    e_dop = std::max(e_dop, testing::maxAbsDifference(dop853.trace, converged.trace, c));
    e_merson = std::max(e_merson, testing::maxAbsDifference(merson.trace, converged.trace, c));
  }
  EXPECT_LT(e_dop, 1e-9);
  EXPECT_LT(e_dop, e_merson / 10);
  EXPECT_LT(dop853.steps, merson.steps / 4);
}

}  // namespace
}  // namespace spacearm::sim
