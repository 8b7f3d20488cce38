// The factory: kinds, defaults of every baseline, integral-state sizes, and its errors.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>

#include "control/ControllerFactory.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"

namespace spacearm::control {
namespace {

model::DemParameters nominal() {
  return model::mapToDem(model::table4());
}
std::vector<Reference> steps() {
  return {StepReference{1.0, 0.0}, StepReference{0.5, 0.0}};
}

ControlOutput evaluateAt(Controller& c, double t) {
  ControlInput in;
  in.t = t;
  in.q = Eigen::Vector2d(0.1, 0.2);
  in.dq = Eigen::Vector2d(0.0, 0.0);
  in.z = Eigen::VectorXd::Zero(c.integralStateSize());
  ControlOutput out;
  c.evaluate(in, out);
  return out;
}

TEST(ControllerFactory, BuildsEveryKindWithItsName) {
  for (const auto& kind : controllerKinds()) {
    // gjm-rmrc follows an end-effector task, not the joint references (GjmRmrcControllerTest).
    if (kind == ControllerKind::GjmRmrc) continue;
    ControllerSettings s;
    s.kind = kind;
    auto c = makeController(s, nominal(), steps());
    EXPECT_EQ(c->name(), nameOf(kind));
    EXPECT_EQ(c->jointCount(), 2);
    EXPECT_EQ(c->integralStateSize(), kind == ControllerKind::FsmpidLiteral ? 4 : 2);
    const ControlOutput out = evaluateAt(*c, 0.5);
    EXPECT_TRUE(out.tau.allFinite()) << nameOf(kind);
    EXPECT_EQ(out.dz.size(), c->integralStateSize());
    // Each joint follows its own reference: at t = 0.5 the steps are on, q_d = (1, 0.5), and
    // e = q_d - q with q = (0.1, 0.2) (Eq. 13).
    EXPECT_EQ(out.qd, Eigen::Vector2d(1.0, 0.5)) << nameOf(kind);
    EXPECT_LT((out.e - Eigen::Vector2d(0.9, 0.3)).norm(), 1e-15) << nameOf(kind);
  }
}

TEST(ControllerFactory, GjmRmrcNeedsItsArmAndPose) {
  ControllerSettings s;
  s.kind = ControllerKind::GjmRmrc;
  EXPECT_THROW(makeController(s, nominal(), steps()), std::invalid_argument);
  s.rmrc = GjmRmrcSettings{};
  s.rmrc->arm = model::table4();
  s.rmrc->initial_q = Eigen::Vector2d(0.1, 0.2);
  const auto c = makeController(s, nominal(), steps());
  EXPECT_EQ(c->name(), "gjm-rmrc");
  EXPECT_EQ(c->integralStateSize(), 4);  // ctc's int e, then q_d - q(0)
  EXPECT_TRUE(c->followsTask());
}

TEST(ControllerFactory, BaselineDefaultGains) {
  ControllerSettings s;
  s.kind = ControllerKind::Smpid;
  ControlOutput out = evaluateAt(*makeController(s, nominal(), steps()), 0);
  EXPECT_DOUBLE_EQ(out.KP(0), 8.0);
  EXPECT_DOUBLE_EQ(out.KD(0), 4.0);
  EXPECT_DOUBLE_EQ(out.KI(1), 8.0);
  s.kind = ControllerKind::Pid;
  out = evaluateAt(*makeController(s, nominal(), steps()), 0);
  EXPECT_DOUBLE_EQ(out.KP(0), 10.0);
  EXPECT_DOUBLE_EQ(out.KD(0), 4.0);
  EXPECT_NEAR(out.KI(1), 25.0 / 3, 1e-14);
  s.kind = ControllerKind::Ctc;
  s.ctc.omega = 2.0;
  out = evaluateAt(*makeController(s, nominal(), steps()), 0);
  EXPECT_DOUBLE_EQ(out.KP(0), 4.0);  // S = de + 2w e + w^2 int e
  EXPECT_DOUBLE_EQ(out.KI(0), 4.0);
  EXPECT_TRUE(std::isnan(out.alpha(0)));
}

TEST(ControllerFactory, LiteralLawIntegratesTheErrorToo) {
  ControllerSettings s;
  s.kind = ControllerKind::FsmpidLiteral;
  const ControlOutput out = evaluateAt(*makeController(s, nominal(), steps()), 1);
  // e = (0.9, 0.3): dz = [K_I e; e].
  EXPECT_DOUBLE_EQ(out.dz(2), 0.9);
  EXPECT_DOUBLE_EQ(out.dz(3), 0.3);
  EXPECT_NEAR(out.dz(0), out.KI(0) * 0.9, 1e-15);
}

TEST(ControllerFactory, Errors) {
  ControllerSettings s;
  s.kind = ControllerKind::OpenLoop;
  EXPECT_THROW(makeController(s, nominal(), steps()), std::invalid_argument);
  s.kind = ControllerKind::Fsmpid;
  EXPECT_THROW(makeController(s, nominal(), {StepReference{}}), std::invalid_argument);
  s.sliding_mode.delta = 0;
  EXPECT_THROW(makeController(s, nominal(), steps()), std::invalid_argument);
  s = {};
  auto c = makeController(s, nominal(), steps());
  ControlInput in;
  in.q = Eigen::Vector2d::Zero();
  in.dq = Eigen::Vector2d::Zero();
  in.z = Eigen::VectorXd::Zero(3);
  ControlOutput out;
  EXPECT_THROW(c->evaluate(in, out), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::control
