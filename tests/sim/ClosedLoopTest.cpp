// Closed-loop runs through sim::ControlledDrive: the paper's step and disturbance cases, V_M, ZOH.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/ControllerFactory.h"
#include "control/Lyapunov.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "plant/Plant.h"
#include "sim/ControlledDrive.h"
#include "sim/Metrics.h"
#include "sim/Simulation.h"

namespace spacearm::sim {
namespace {

constexpr double kDuration = 40.0;
constexpr double kOutputInterval = 0.01;

// Forwards to a ControlledDrive and keeps, for every output instant k * interval, the last input
// it was evaluated at there: the recorder's, at the accepted state (z is not in the trace).
class RecordingDrive : public plant::JointDrive {
 public:
  explicit RecordingDrive(std::shared_ptr<const ControlledDrive> drive)
      : drive_(std::move(drive)) {}
  int auxiliaryStateSize() const override { return drive_->auxiliaryStateSize(); }
  double nextBreakpoint(double t) const override { return drive_->nextBreakpoint(t); }
  void evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                Eigen::VectorXd& dz) const override {
    drive_->evaluate(in, tau, dz);
    const long k = std::lround(in.t / kOutputInterval);
    if (std::min(kDuration, gridPoint(0.0, kOutputInterval, k)) == in.t) inputs_[k] = in;
  }
  const std::map<long, plant::DriveInput>& inputs() const { return inputs_; }

 private:
  std::shared_ptr<const ControlledDrive> drive_;
  mutable std::map<long, plant::DriveInput> inputs_;
};

// The step case: joint 2 -> 1 rad, joint 3 -> 0.5 rad at t = 0.
std::vector<control::Reference> stepReferences() {
  return {control::StepReference{1.0, 0.0, 0.0}, control::StepReference{0.5, 0.0, 0.0}};
}

struct ClosedLoopRun {
  std::shared_ptr<ControlledDrive> drive;
  std::shared_ptr<RecordingDrive> recorder;
  RunResult run;
  double seconds = 0;
};

struct Case {
  std::string kind = "fsmpid";
  plant::PlantKind plant = plant::PlantKind::FreeFloating;
  Disturbances disturbances;
  std::optional<SamplingSettings> sampling;
  double accuracy = IntegratorSettings{}.accuracy;
};

ClosedLoopRun runClosedLoop(const Case& c) {
  control::ControllerSettings settings;
  settings.kind = control::controllerKindNamed(c.kind).value();
  // The exact model: the controller's estimate is the plant's own parameters.
  const model::ManipulatorParameters params = model::table4();
  ClosedLoopRun r;
  r.drive = std::make_shared<ControlledDrive>(
      control::makeController(settings, model::mapToDem(params), stepReferences()), c.disturbances,
      c.sampling);
  r.recorder = std::make_shared<RecordingDrive>(r.drive);
  const plant::Plant plant(c.plant, params, r.recorder);
  RunSettings run;
  run.duration = kDuration;
  run.output_interval = kOutputInterval;
  run.integrator.accuracy = c.accuracy;
  const auto start = std::chrono::steady_clock::now();
  r.run = simulate(plant, plant::InitialConditions{}, run);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ run ] " << c.kind << (c.plant == plant::PlantKind::Dem ? " dem" : " ff")
            << (c.sampling ? " sampled" : "") << (c.disturbances.empty() ? "" : " disturbed")
            << " accuracy " << c.accuracy << ": " << r.seconds << " s, " << r.run.steps
            << " steps\n";
  return r;
}

Series errorOf(const Trace& trace, int joint, double qd) {
  Series e = trace.column("q" + std::to_string(joint + 2));
  for (double& x : e) x = qd - x;
  return e;
}

const double kTargets[2] = {1.0, 0.5};

// The controller output at the recorded state of the output instant at time t.
DriveEvaluation outputAt(const ClosedLoopRun& r, double t) {
  const auto it = r.recorder->inputs().find(std::lround(t / kOutputInterval));
  if (it == r.recorder->inputs().end()) throw std::runtime_error("no recorded input");
  return r.drive->evaluateAt(it->second);
}

// --- The drive on its own ---

TEST(ControlledDrive, BreakpointsAreTheSortedUnionOfEdgesAndDisturbanceSwitches) {
  control::ControllerSettings settings;
  std::vector<control::Reference> refs{control::PulseReference{5.0, 25.0, 0.5},
                                       control::StepReference{1.0, 5.0, 0.0}};
  const auto from = [](double start, double end = std::numeric_limits<double>::infinity()) {
    DisturbanceTimeLaw law;
    law.start = start;
    law.end = end;
    return law;
  };
  Disturbances ds;
  ds.joints = {{{1.0, from(20.0)}}, {{1.0, from(5.0)}, {2.0, from(30.0, 40.0)}}};
  ControlledDrive drive(
      control::makeController(settings, model::mapToDem(model::table4()), std::move(refs)), ds);
  EXPECT_EQ(drive.breakpointsBefore(100), (std::vector<double>{5.0, 20.0, 25.0, 30.0, 40.0}));
  EXPECT_EQ(drive.auxiliaryStateSize(), drive.controller().integralStateSize());
  const Eigen::VectorXd d = drive.disturbance(2, 25.0, 25.0);
  EXPECT_EQ(d(0), 1.0);
  EXPECT_EQ(d(1), 1.0);
  EXPECT_EQ(drive.disturbance(2, 30.0, 30.0)(1), 3.0);
  EXPECT_EQ(drive.disturbance(2, 40.0, 40.0)(1), 1.0);  // the second step is off at its end
  EXPECT_EQ(drive.disturbance(2, 19.9, 19.9)(0), 0.0);
  EXPECT_FALSE(drive.appliesExternalWrenches());
  ds.joints[0][0].law.end = 20.0;  // ends as it starts
  EXPECT_THROW(
      ControlledDrive(control::makeController(settings, model::mapToDem(model::table4()),
                                              {control::StepReference{}, control::StepReference{}}),
                      ds),
      std::invalid_argument);
}

plant::DriveInput restInput(double t, double epoch, int nz) {
  plant::DriveInput in;
  in.t = t;
  in.epoch = epoch;
  in.q = Eigen::VectorXd::Zero(2);
  in.dq = Eigen::VectorXd::Zero(2);
  in.z = Eigen::VectorXd::Zero(nz);
  return in;
}

TEST(ControlledDrive, AStageAtTheNextEdgeSeesTheReferenceBeforeIt) {
  control::ControllerSettings settings;
  std::vector<control::Reference> refs{control::PulseReference{5.0, 25.0, 0.5},
                                       control::PulseReference{5.0, 25.0, 0.5}};
  ControlledDrive drive(
      control::makeController(settings, model::mapToDem(model::table4()), std::move(refs)));
  const int nz = drive.auxiliaryStateSize();
  // The last stage of the step that ends at the edge: epoch still 0, t = 5.
  EXPECT_EQ(drive.evaluateAt(restInput(5.0, 0.0, nz)).control.qd(0), 0.0);
  // After the simulation advanced the epoch there, the reference has jumped.
  EXPECT_EQ(drive.evaluateAt(restInput(5.0, 5.0, nz)).control.qd(0), 0.5);
  EXPECT_EQ(drive.lastOutput().qd(1), 0.5);
  EXPECT_EQ(drive.evaluateAt(restInput(25.0, 5.0, nz)).control.qd(0), 0.5);
  EXPECT_EQ(drive.evaluateAt(restInput(25.0, 25.0, nz)).control.qd(0), 0.0);
  // Inside a step the reference is the one at t itself.
  EXPECT_EQ(drive.evaluateAt(restInput(4.9, 0.0, nz)).control.qd(0), 0.0);
}

TEST(ControlledDrive, SampledModeHoldsTheOutputOfTheSampleInstant) {
  control::ControllerSettings settings;
  settings.kind = control::ControllerKind::Pid;  // tau = K_D de + K_P e + z: easy to predict
  ControlledDrive drive(
      control::makeController(settings, model::mapToDem(model::table4()), stepReferences()),
      Disturbances{
          {{JointDisturbance{1.0, DisturbanceTimeLaw{DisturbanceTimeLaw::Kind::Step, 0.0025}}}},
          {}},
      SamplingSettings{1000.0, 0.01});
  // 1, ..., 9 ms and the disturbance start (0 is the start itself, not a breakpoint after it)
  EXPECT_EQ(drive.breakpointsBefore(1.0), (std::vector<double>{0.001, 0.002, 0.0025, 0.003, 0.004,
                                                               0.005, 0.006, 0.007, 0.008, 0.009}));
  const int nz = drive.auxiliaryStateSize();
  Eigen::VectorXd tau, dz;

  drive.evaluate(restInput(0.002, 0.002, nz), tau, dz);  // the sample at 2 ms, at rest
  const Eigen::VectorXd tau_held = tau, dz_held = dz;
  EXPECT_NEAR(tau(0), 10.0 * 1.0, 1e-12);  // K_P e, K_P = 10
  // A later stage, with another state and time: the held output.
  plant::DriveInput later = restInput(0.0027, 0.002, nz);
  later.q << 0.3, 0.2;
  later.dq << 1.0, -1.0;
  later.z = Eigen::VectorXd::Constant(nz, 0.7);
  drive.evaluate(later, tau, dz);
  EXPECT_EQ(tau, tau_held);
  EXPECT_EQ(dz, dz_held);
  // The disturbance start (2.5 ms) is not a sample: the control stays held, the disturbance adds.
  later.t = later.epoch = 0.0025;
  drive.evaluate(later, tau, dz);
  EXPECT_EQ(tau(0), tau_held(0) + 1.0);
  EXPECT_EQ(dz, dz_held);
  // The last stage of the step ending at the next sample: still the old sample (left limit).
  later.t = 0.003;
  drive.evaluate(later, tau, dz);
  EXPECT_EQ(tau(0), tau_held(0) + 1.0);
  // At the next sample, the new state is measured.
  later.epoch = 0.003;
  drive.evaluate(later, tau, dz);
  EXPECT_NEAR(tau(0), 4.0 * -1.0 + 10.0 * 0.7 + 0.7 + 1.0, 1e-12);
  // A stage after a sample that was never evaluated at its instant cannot be held.
  EXPECT_THROW(drive.evaluate(restInput(0.0045, 0.004, nz), tau, dz), std::logic_error);
}

// --- Closed-loop runs ---

// Every law with integral action removes the steady-state error, and overshoots the step.
TEST(ClosedLoop, StepCaseHasNoSteadyStateErrorAndOvershoots) {
  for (const std::string kind : {"fsmpid", "smpid", "pid", "ctc"}) {
    SCOPED_TRACE(kind);
    Case c;
    c.kind = kind;
    const ClosedLoopRun r = runClosedLoop(c);
    ASSERT_TRUE(r.run.ok) << r.run.failure;
    const Series& t = r.run.trace.column("t");
    ASSERT_NEAR(t.back(), kDuration, 1e-12);
    for (int j = 0; j < 2; ++j) {
      const double sse = *tailError(t, errorOf(r.run.trace, j, kTargets[j]), 0.0);
      const auto response = edgeResponse(t, r.run.trace.column("q" + std::to_string(j + 2)),
                                         control::ReferenceEdge{0.0, 0.0, kTargets[j]}, kDuration);
      ASSERT_TRUE(response);
      std::cout << "[ step ] " << kind << " joint " << j + 2 << ": overshoot "
                << response->overshoot_percent << " %, steady-state error " << sse << " rad\n";
      EXPECT_LT(sse, 1e-4);
      // With no gravity or friction the integral of K_I e over the step must vanish.
      EXPECT_GT(response->overshoot_percent, 1.0);
    }
  }
}

// k2 = 0.1 below the 1 N m disturbance: S = K_D de + K_P e + z settles where
// k1 S + k2 sat(S / delta) = -d, S = -(d - k2) / k1 = -0.9, and the integral removes the error.
TEST(ClosedLoop, DisturbanceLeavesSAtMinusPointNineAndTheErrorReturnsToZero) {
  Case c;
  DisturbanceTimeLaw from20;
  from20.start = 20.0;
  c.disturbances.joints = {{JointDisturbance{1.0, from20}}, {JointDisturbance{1.0, from20}}};
  const ClosedLoopRun r = runClosedLoop(c);
  ASSERT_TRUE(r.run.ok) << r.run.failure;
  const DriveEvaluation end = outputAt(r, kDuration);
  // The recorded input is the trace's last row.
  EXPECT_EQ(end.control.e(0), kTargets[0] - r.run.trace.column("q2").back());
  for (int j = 0; j < 2; ++j) {
    std::cout << "[ disturbance ] joint " << j + 2 << ": S(40) + 0.9 = " << end.control.S(j) + 0.9
              << ", e(40) = " << end.control.e(j) << ", de(40) = " << end.control.de(j)
              << ", tau_plant(40) = " << end.tau(j) << "\n";
    // At rest tau_plant = M* ddq_r + C* dq_r + k1 (S + 0.9), so S + 0.9 measures the residual
    // torque of the transient: 1e-4 allows 1e-4 N m, a ten-thousandth of the disturbance.
    EXPECT_NEAR(end.control.S(j), -0.9, 1e-4);
    EXPECT_LT(std::abs(r.run.trace.column("tau" + std::to_string(j + 2)).back()), 1e-4);
    EXPECT_LT(std::abs(end.control.e(j)), 1e-3);
    EXPECT_EQ(end.disturbance(j), 1.0);
  }
  // Before the disturbance S was near zero, so the shift is the disturbance's doing.
  const DriveEvaluation before = outputAt(r, 19.99);
  for (int j = 0; j < 2; ++j) EXPECT_LT(std::abs(before.control.S(j)), 0.05);
}

// Fixed gains on an exact model: dV_M/dt = -s^T (k1 K_D s + k2 sat(S / delta)) <= 0.
TEST(ClosedLoop, InertiaLyapunovFunctionDoesNotIncreaseOutsideTheBoundaryLayer) {
  Case c;
  c.kind = "smpid";
  const ClosedLoopRun r = runClosedLoop(c);
  ASSERT_TRUE(r.run.ok) << r.run.failure;
  const control::SlidingModeParameters sm;  // delta of the default settings
  const Series& t = r.run.trace.column("t");
  double v_prev = 0;
  bool outside_prev = false;
  int checked = 0;
  double worst_increase = -INFINITY, v0 = 0, v_min_outside = INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const DriveEvaluation ev = outputAt(r, t[i]);
    ASSERT_NEAR(ev.control.e(1), kTargets[1] - r.run.trace.column("q3")[i], 0.0);
    const double v = control::inertiaLyapunov(ev.control.S, ev.control.KD, ev.control.Mstar);
    const bool outside = ev.control.S.lpNorm<Eigen::Infinity>() > sm.delta;
    if (i == 0) v0 = v;
    if (outside) v_min_outside = std::min(v_min_outside, v);
    if (outside && outside_prev) {
      ++checked;
      worst_increase = std::max(worst_increase, v - v_prev);
      EXPECT_LE(v, v_prev + 1e-9 * v_prev + 1e-12) << "t = " << t[i];
    }
    v_prev = v;
    outside_prev = outside;
  }
  std::cout << "[ V_M ] " << checked << " sample pairs outside the layer, V_M(0) = " << v0
            << ", smallest V_M outside " << v_min_outside << ", worst increase " << worst_increase
            << "\n";
  // The check covered the reaching phase: S(0) = K_P e(0) = (8, 4) and the layer is |S| <= 0.05,
  // so V_M falls by a factor of order (0.05 / 8)^2 before S enters it.
  EXPECT_GE(checked, 20);
  EXPECT_LT(v_min_outside, 1e-2 * v0);
}

TEST(ClosedLoop, SampledAtOneKilohertzMatchesContinuousIae) {
  Case continuous;
  Case sampled;
  sampled.sampling = SamplingSettings{1000.0, kDuration};
  const ClosedLoopRun a = runClosedLoop(continuous);
  const ClosedLoopRun b = runClosedLoop(sampled);
  ASSERT_TRUE(a.run.ok) << a.run.failure;
  ASSERT_TRUE(b.run.ok) << b.run.failure;
  for (int j = 0; j < 2; ++j) {
    const double iae_a =
        integralAbsoluteError(a.run.trace.column("t"), errorOf(a.run.trace, j, kTargets[j]));
    const double iae_b =
        integralAbsoluteError(b.run.trace.column("t"), errorOf(b.run.trace, j, kTargets[j]));
    const double rel = std::abs(iae_b - iae_a) / iae_a;
    std::cout << "[ sampled ] joint " << j + 2 << ": IAE continuous " << iae_a << ", sampled "
              << iae_b << ", relative difference " << rel << "\n";
    EXPECT_LT(rel, 0.01);
    // The hold is in effect: the runs differ at all.
    EXPECT_GT(std::abs(iae_b - iae_a), 0.0);
  }
}

TEST(ClosedLoop, DemAndFreeFloatingPlantsGiveTheSameJointTrajectories) {
  Case ff;
  Case dem;
  dem.plant = plant::PlantKind::Dem;
  const ClosedLoopRun a = runClosedLoop(ff);
  const ClosedLoopRun b = runClosedLoop(dem);
  ASSERT_TRUE(a.run.ok) << a.run.failure;
  ASSERT_TRUE(b.run.ok) << b.run.failure;
  ASSERT_EQ(a.run.trace.rowCount(), b.run.trace.rowCount());
  for (const char* column : {"q2", "q3"}) {
    const Series &x = a.run.trace.column(column), &y = b.run.trace.column(column);
    double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
    std::cout << "[ dem vs ff ] " << column << ": max difference " << d << " rad\n";
    EXPECT_LT(d, 1e-7);
  }
}

}  // namespace
}  // namespace spacearm::sim
