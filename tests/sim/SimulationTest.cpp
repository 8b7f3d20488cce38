// The integration loop: interpolated output rows against landed ones, both sides of an input
// jump in the full-rate record, and the drive evaluated once per input.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/ControllerFactory.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "sim/ControlledDrive.h"
#include "sim/RunHelpers.h"

namespace spacearm::sim {
namespace {

using testing::maxAbsDifference;

// The paper's pulse case (edges at 5 s and 25 s), shortened to 12 s.
scenario::Scenario pulseCase(bool interpolate) {
  scenario::Scenario sc = scenario::embeddedScenario("paper-pulse");
  sc.run.duration = 12;
  sc.run.integrator.interpolate_output = interpolate;
  return sc;
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

// Cubic Hermite rows between steps of ~10-60 ms: their error is far below what a plot or a
// metric can show, and the integrator takes its own steps instead of landing on every row.
TEST(Simulation, InterpolatedRowsAgreeWithLandedRows) {
  for (const auto controller : {control::ControllerKind::Fsmpid, control::ControllerKind::Ctc}) {
    const auto a = scenario::runController(pulseCase(true), controller);
    const auto b = scenario::runController(pulseCase(false), controller);
    ASSERT_TRUE(a.result.ok && b.result.ok) << a.result.failure << b.result.failure;
    ASSERT_EQ(a.result.trace.rowCount(), b.result.trace.rowCount());
    EXPECT_EQ(a.result.trace.column("t"), b.result.trace.column("t"));  // the same instants
    for (const char* c : {"q2", "q3", "dq2", "base_qw", "base_qz", "ee_x", "com_x"})
      EXPECT_LT(maxAbsDifference(a.result.trace, b.result.trace, c), 1e-7)
          << control::nameOf(controller) << c;
    for (const char* c : {"tau2", "tau3", "S2", "V"})
      EXPECT_LT(maxAbsDifference(a.result.trace, b.result.trace, c), 1e-6)
          << control::nameOf(controller) << c;
    EXPECT_LT(a.result.steps, b.result.steps * 0.9) << control::nameOf(controller);
    // Quaternion norms stay projected.
    const Trace& t = a.result.trace;
    for (std::size_t i = 0; i < t.rowCount(); ++i) {
      const double n = std::hypot(std::hypot(t.column("base_qw")[i], t.column("base_qx")[i]),
                                  std::hypot(t.column("base_qy")[i], t.column("base_qz")[i]));
      ASSERT_NEAR(n, 1.0, 1e-11) << "row " << i;
    }
    // Integral metrics on the full-rate record do not see the difference.
    const RunMetrics &ma = *a.metrics, &mb = *b.metrics;
    for (int j = 0; j < 2; ++j) {
      EXPECT_LT(relative(ma.joints[j].iae, mb.joints[j].iae), 1e-5)
          << control::nameOf(controller) << j;
      EXPECT_LT(relative(ma.joints[j].peak_torque, mb.joints[j].peak_torque), 1e-6);
    }
    // Within the metrics' accuracy (docs/integrator.md): ctc's effort moves by 2.6e-5, its
    // torque peaking at each edge, where the two step sequences differ most.
    EXPECT_LT(relative(ma.effort, mb.effort), 1e-4) << control::nameOf(controller);
  }
}

// At t = 5 s the reference jumps: the full-rate record holds the left limit (the old reference,
// q_d = 0) and the right limit (q_d = 0.5) at the same t, and the row of the output trace there
// shows the right limit. With a PD-like law the torque jumps by K_P * 0.5 there.
TEST(Simulation, FullRateRecordHoldsBothSidesOfAJump) {
  for (bool interpolate : {true, false}) {
    const auto r = scenario::runController(pulseCase(interpolate), control::ControllerKind::Pid);
    ASSERT_TRUE(r.result.ok) << r.result.failure;
    const Trace& d = r.result.full_rate;
    const auto& t = d.column("t");
    int at_edge = 0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      ASSERT_LE(t[i], t[i + 1]);
      if (t[i] == 5.0 && t[i + 1] == 5.0) {
        ++at_edge;
        EXPECT_EQ(d.column("qd2")[i], 0.0);
        EXPECT_EQ(d.column("qd2")[i + 1], 0.5);
        EXPECT_GT(d.column("tau2")[i + 1] - d.column("tau2")[i], 0.1);
        EXPECT_EQ(d.column("q2")[i], d.column("q2")[i + 1]);  // the state does not jump
      }
    }
    EXPECT_EQ(at_edge, 1) << "interpolate " << interpolate;
    const Trace& out = r.result.trace;
    const std::size_t row = 250;  // t = 5 s at 0.02 s
    ASSERT_EQ(out.column("t")[row], 5.0);
    EXPECT_EQ(out.column("qd2")[row], 0.5);
  }
}

// Counts the evaluations of the law it wraps.
class CountingController : public control::Controller {
 public:
  explicit CountingController(std::unique_ptr<control::Controller> inner)
      : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  int jointCount() const override { return inner_->jointCount(); }
  int integralStateSize() const override { return inner_->integralStateSize(); }
  void evaluate(const control::ControlInput& in, control::ControlOutput& out) override {
    ++*count;
    inner_->evaluate(in, out);
  }
  const std::vector<control::Reference>& references() const override {
    return inner_->references();
  }
  std::shared_ptr<int> count = std::make_shared<int>(0);

 private:
  std::unique_ptr<control::Controller> inner_;
};

// Anti-windup by clamping: a joint whose commanded torque is past its limit gets dz = 0; the other
// joint, within its limit, integrates as the law says; without clamping both integrate.
TEST(ControlledDrive, ClampingHoldsTheIntegralOfASaturatedJointOnly) {
  control::ControllerSettings settings;
  settings.kind = control::ControllerKind::Pid;
  const auto law = [&] {
    return control::makeController(
        settings, model::mapToDem(model::table4()),
        {control::StepReference{1.0, 0.0, 0.0}, control::StepReference{0.0, 0.0, 0.0}});
  };
  plant::DriveInput in;
  in.t = 0.5;
  in.epoch = 0.5;
  in.q = Eigen::Vector2d(0.0, 0.001);
  in.dq = Eigen::Vector2d(0.0, 0.0);
  in.z = Eigen::Vector2d::Zero();
  const ControlledDrive free(law(), {}, std::nullopt, {0.01, 1e6});
  const ControlledDrive clamped(law(), {}, std::nullopt, {0.01, 1e6}, /*clamp_integrals=*/true);
  Eigen::VectorXd tau_free, dz_free, tau, dz;
  free.evaluate(in, tau_free, dz_free);
  clamped.evaluate(in, tau, dz);
  ASSERT_GT(std::abs(clamped.lastOutput().tau(0)), 0.01);  // joint 2 asks past its 0.01 N m
  ASSERT_LT(std::abs(clamped.lastOutput().tau(1)), 1e6);
  EXPECT_EQ(tau, tau_free);  // the torque is clipped either way
  EXPECT_NE(dz_free(0), 0.0);
  EXPECT_EQ(dz(0), 0.0);
  EXPECT_EQ(dz(1), dz_free(1));
  EXPECT_NE(dz(1), 0.0);
}

TEST(ControlledDrive, EvaluatesTheLawOncePerInput) {
  control::ControllerSettings settings;
  settings.kind = control::ControllerKind::Fsmpid;
  auto counting = std::make_unique<CountingController>(control::makeController(
      settings, model::mapToDem(model::table4()),
      {control::StepReference{1.0, 0.0, 0.0}, control::StepReference{0.5, 0.0, 0.0}}));
  const std::shared_ptr<int> count = counting->count;
  const ControlledDrive drive(std::move(counting));
  plant::DriveInput in;
  in.t = 1.0;
  in.q = Eigen::Vector2d(0.2, 0.1);
  in.dq = Eigen::Vector2d(0.3, -0.1);
  in.z = Eigen::VectorXd::Constant(drive.auxiliaryStateSize(), 0.01);
  Eigen::VectorXd tau, dz;
  drive.evaluate(in, tau, dz);
  const Eigen::VectorXd tau_first = tau;
  const DriveEvaluation again = drive.evaluateAt(in);
  EXPECT_EQ(*count, 1);
  EXPECT_EQ(again.tau, tau_first);
  for (int change = 0; change < 4; ++change) {
    plant::DriveInput other = in;
    if (change == 0) other.t = 1.5;
    if (change == 1) other.q(1) += 1e-9;
    if (change == 2) other.dq(0) -= 1e-9;
    if (change == 3) other.z(0) += 1e-9;
    drive.evaluate(other, tau, dz);
    EXPECT_EQ(*count, 2 + change) << "change " << change;
  }
  drive.evaluate(in, tau, dz);  // back to the first input: evaluated again, same torque
  EXPECT_EQ(*count, 6);
  EXPECT_EQ(tau, tau_first);
}

}  // namespace
}  // namespace spacearm::sim
