// The task's time law and paths, the damped pseudo-inverse, and the joint rates of rmrc and rns
// checked against the GJM's own velocity relations.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "control/ControllerFactory.h"
#include "control/EndEffectorTask.h"
#include "control/GjmRmrcController.h"
#include "model/GeneralizedJacobian.h"

namespace spacearm::control {
namespace {

TEST(EndEffectorTask, QuinticTimeLawRunsFromRestToRest) {
  const double start = 1.0, T = 4.0;
  EXPECT_EQ(quinticTimeLaw(start, T, 0.5).s, 0.0);
  EXPECT_EQ(quinticTimeLaw(start, T, 9.0).s, 1.0);
  EXPECT_NEAR(quinticTimeLaw(start, T, start + T / 2).s, 0.5, 1e-15);
  EXPECT_NEAR(quinticTimeLaw(start, T, start + T / 2).ds, 15.0 / 8.0 / T, 1e-15);
  EXPECT_EQ(quinticTimeLaw(start, T, start).ds, 0.0);
  EXPECT_EQ(quinticTimeLaw(start, T, start + T).ds, 0.0);
  for (double t : {1.3, 2.2, 4.1}) {
    const double h = 1e-6;
    const double fd =
        (quinticTimeLaw(start, T, t + h).s - quinticTimeLaw(start, T, t - h).s) / (2 * h);
    EXPECT_NEAR(quinticTimeLaw(start, T, t).ds, fd, 1e-8) << t;
  }
}

TEST(EndEffectorTask, CircularPathTurnsAboutItsAxis) {
  EndEffectorTask task;
  task.path = TaskPath::Circular;
  task.center = Eigen::Vector3d(0, 0, 1);
  task.axis = Eigen::Vector3d::UnitZ();
  task.angle = M_PI / 2;
  task.duration = 2.0;
  const Eigen::Vector3d p0(1, 0, 1);
  EXPECT_LT((taskEndPoint(task, p0) - Eigen::Vector3d(0, 1, 1)).norm(), 1e-15);
  for (double t : {0.3, 1.0, 1.7}) {
    const TaskSample s = sampleTask(task, p0, Eigen::Matrix3d::Identity(), t);
    EXPECT_NEAR((s.x - task.center).norm(), 1.0, 1e-15);
    const double h = 1e-6;
    const Eigen::Vector3d fd = (sampleTask(task, p0, Eigen::Matrix3d::Identity(), t + h).x -
                                sampleTask(task, p0, Eigen::Matrix3d::Identity(), t - h).x) /
                               (2 * h);
    EXPECT_LT((s.v - fd).norm(), 1e-8) << t;
  }
  // The quintic's peak speed: 15/8 of the arc's length over the duration.
  EXPECT_NEAR(peakTaskSpeed(task, p0), 15.0 / 8.0 * (M_PI / 2) / 2.0, 1e-15);
}

TEST(EndEffectorTask, OrientationGoesAlongTheGeodesic) {
  EndEffectorTask task;
  task.orientation_rpy = Eigen::Vector3d(0, 0, 0.8);  // a yaw of 0.8 rad
  task.duration = 1.0;
  const TaskSample mid =
      sampleTask(task, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0.5);
  EXPECT_NEAR(orientationError(mid.R, Eigen::Matrix3d::Identity()).z(), 0.4, 1e-15);
  EXPECT_NEAR(mid.w.z(), 0.8 * 15.0 / 8.0, 1e-14);
}

TEST(DampedPseudoInverse, IsTheMoorePenroseOneAwayFromSingularities) {
  Eigen::MatrixXd J(2, 3);
  J << 1, 0.5, 0, 0, 1, 2;
  const Eigen::MatrixXd plain = J.transpose() * (J * J.transpose()).inverse();
  EXPECT_LT((dampedPseudoInverse(J, 0.1, 0.05) - plain).norm(), 1e-14);
  // Rank one: the damped inverse stays bounded by 1 / (2 lambda) where the plain one blows up.
  Eigen::MatrixXd S(2, 2);
  S << 1, 1, 1, 1 + 1e-12;
  EXPECT_LE(dampedPseudoInverse(S, 0.1, 0.05).norm(), 1 / (2 * 0.1) + 1e-9);
}

// A 6-joint spatial arm on a light base: redundant for a 3-D position task with 3 to spare.
model::ManipulatorParameters sixJointArm() {
  model::ManipulatorParameters p;
  model::BodyParameters base;
  base.mass = 50;
  base.inertia = Eigen::Vector3d(8, 9, 10).asDiagonal();
  base.R = Eigen::Vector3d(0, 0, 0.5);
  p.bodies.push_back(base);
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (const auto& axis : axes) {
    model::BodyParameters b;
    b.mass = 4;
    b.inertia = Eigen::Vector3d(0.1, 0.12, 0.05).asDiagonal();
    b.L = Eigen::Vector3d(0.05, 0, 0.2);
    b.R = Eigen::Vector3d(0, 0.03, 0.2);
    p.bodies.push_back(b);
    p.joint_axes.push_back(axis);
  }
  return p;
}

GjmRmrcSettings reachSettings(TaskMode mode) {
  GjmRmrcSettings s;
  s.arm = sixJointArm();
  s.initial_q = (Eigen::VectorXd(6) << 0.1, 0.4, -0.7, 0.2, 0.5, -0.3).finished();
  s.task.mode = mode;
  s.task.duration = 2.0;
  s.task.target = poseAtRest(s.arm, s.initial_q, Eigen::Quaterniond::Identity()).p +
                  Eigen::Vector3d(0.1, -0.2, 0.05);
  return s;
}

// Mid-motion, off the path: J* dq_d is the commanded velocity v_d + K_x e_x (the GJM's own
// relation, at zero momentum), and under rns the base's angular velocity from H_b^-1 H_bm dq_d is
// zero where under rmrc it is not.
TEST(TaskRates, RmrcAndRnsGiveTheCommandedVelocity) {
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.15, 0.35, -0.6, 0.25, 0.45, -0.2).finished();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d p0(0.01, -0.02, 0.03);
  for (TaskMode mode : {TaskMode::Rmrc, TaskMode::Rns}) {
    const GjmRmrcSettings s = reachSettings(mode);
    TaskRates rates(s);
    Eigen::Vector3d x_d, x;
    const Eigen::VectorXd dq = rates.rates(0.8, q, R, p0, x_d, x);
    const model::GeneralizedJacobian& g = rates.jacobian();
    const TaskSample d = sampleTask(s.task, rates.start().p, rates.start().R, 0.8);
    EXPECT_LT((x - g.p_E).norm(), 1e-15);
    const Eigen::Vector3d command = d.v + s.task.gain * (d.x - x);
    EXPECT_LT((g.J_star.topRows(3) * dq - command).norm(), 1e-10 * command.norm());
    const double w0 = model::baseVelocity(g, dq).tail<3>().norm();
    if (mode == TaskMode::Rns) {
      EXPECT_LT(w0, 1e-12 * dq.norm());
    } else {
      EXPECT_GT(w0, 1e-3 * dq.norm());
    }
  }
}

TEST(TaskRates, RnsNeedsThreeJointsToSpare) {
  GjmRmrcSettings s = reachSettings(TaskMode::Rns);
  s.task.orientation_rpy = Eigen::Vector3d::Zero();  // 6-D: 9 joints needed
  EXPECT_THROW(TaskRates{s}, std::invalid_argument);
}

// dq_d of TaskRates at the state carried along the motion by s seconds: q + s dq, the base moved
// and turned by s times its zero-momentum velocity (as the controller's difference does).
Eigen::VectorXd ratesAlong(TaskRates& rates, const ControlInput& in, double s) {
  Eigen::Vector3d x_d, x;
  const Eigen::Matrix3d R = in.base_attitude.toRotationMatrix();
  rates.rates(in.t, in.q, R, in.base_position, x_d, x);
  const Eigen::Matrix<double, 6, 1> xb = model::baseVelocity(rates.jacobian(), in.dq);
  const Eigen::Vector3d w = s * xb.tail<3>();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  return rates.rates(in.t + s, in.q + s * in.dq, turn * R, in.base_position + s * xb.head<3>(), x_d,
                     x);
}

// ddq_d, the joint law's feedforward, against Richardson's extrapolation of central differences
// of dq_d at 1 and 0.5 ms (error O(h^4)), mid-motion and off the path, on the test arm made 15
// times as long: its end effector some 15 m from G's origin, where x_d - x loses its last bits
// (1e-15 m). Measured: 2.3e-11 (rmrc) and 7.4e-11 (rns) of |ddq_d|; a difference of the whole
// command over +-1e-6 s, which stalled CPodes on such an arm, was 1.0e-9 off.
TEST(GjmRmrcController, FeedforwardIsTheDerivativeOfTheResolvedRates) {
  for (TaskMode mode : {TaskMode::Rmrc, TaskMode::Rns}) {
    GjmRmrcSettings s = reachSettings(mode);
    for (model::BodyParameters& b : s.arm.bodies) {
      b.L *= 15;
      b.R *= 15;
      b.inertia *= 225;
    }
    const Eigen::Quaterniond attitude(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
    s.initial_base_attitude = attitude;
    const EndEffectorPose start = poseAtRest(s.arm, s.initial_q, attitude);
    s.task.target = start.p + Eigen::Vector3d(1.5, -3, 0.75);
    ASSERT_GT(start.p.norm(), 10);

    ControlInput in;
    in.t = 0.8;
    in.q = s.initial_q + (Eigen::VectorXd(6) << 0.02, -0.01, 0.03, 0.0, -0.02, 0.01).finished();
    in.dq = (Eigen::VectorXd(6) << 0.05, -0.1, 0.08, 0.02, -0.04, 0.06).finished();
    in.z = Eigen::VectorXd::Zero(12);
    in.base_attitude = attitude;
    model::GeneralizedJacobian g(s.arm);
    computeGeneralizedJacobian(s.arm, attitude.toRotationMatrix(), Eigen::Vector3d::Zero(), in.q,
                               g);
    in.base_position = -g.p_GC;  // C0 at G's origin, as the task's start assumes
    ControllerSettings settings;
    settings.kind = ControllerKind::GjmRmrc;
    settings.rmrc = s;
    const std::unique_ptr<Controller> c = makeController(
        settings, model::mapToDem(s.arm), std::vector<Reference>(6, StepReference{0.0, 0.0, 0.0}));
    ControlOutput out;
    c->evaluate(in, out);

    TaskRates rates(s);
    const auto central = [&](double h) {
      return ((ratesAlong(rates, in, h) - ratesAlong(rates, in, -h)) / (2 * h)).eval();
    };
    const Eigen::VectorXd d1 = central(1e-3), d2 = central(5e-4);
    const Eigen::VectorXd reference = (4 * d2 - d1) / 3;
    ASSERT_GT(reference.norm(), 1e-3);
    EXPECT_LT((out.ddqd - reference).norm(), 3e-10 * reference.norm())
        << (mode == TaskMode::Rns ? "rns: " : "rmrc: ") << (out.ddqd - reference).transpose();
  }
}

// Over fsmpid the joint law tracks the resolved motion, not its references (steps to 1 rad here):
// q_d = q(0) + the last n entries of z, e = q_d - q, fsmpid's own dz = K_I e ahead of dq_d, and
// its scheduled gains are the fuzzy map's at (e, de).
TEST(GjmRmrcController, HandsTheResolvedMotionToItsJointLaw) {
  const GjmRmrcSettings s = reachSettings(TaskMode::Rmrc);
  ControllerSettings settings;
  settings.kind = ControllerKind::GjmRmrc;
  settings.rmrc = s;
  const model::DemParameters estimate = model::mapToDem(s.arm);
  const std::vector<Reference> steps(6, StepReference{1.0, 0.0, 0.0});
  for (ControllerKind law : {ControllerKind::Fsmpid, ControllerKind::FsmpidLiteral,
                             ControllerKind::Pid, ControllerKind::Ctc}) {
    settings.rmrc_joint_law = law;
    const std::unique_ptr<Controller> c = makeController(settings, estimate, steps);
    const int law_size = law == ControllerKind::FsmpidLiteral ? 12 : 6;
    ASSERT_EQ(c->integralStateSize(), law_size + 6) << nameOf(law);
    ControlInput in;
    in.t = 0.9;
    in.q = s.initial_q + Eigen::VectorXd::Constant(6, 0.01);
    in.dq = Eigen::VectorXd::Constant(6, -0.02);
    in.z = Eigen::VectorXd::LinSpaced(law_size + 6, -0.01, 0.02);
    ControlOutput out;
    c->evaluate(in, out);
    const Eigen::VectorXd qd = s.initial_q + in.z.tail(6);
    EXPECT_LT((out.qd - qd).norm(), 1e-15) << nameOf(law);
    EXPECT_LT((out.e - (qd - in.q)).norm(), 1e-15) << nameOf(law);
    EXPECT_LT((out.dz.tail(6) - out.dqd).norm(), 1e-15) << nameOf(law);
    ASSERT_EQ(out.dz.size(), law_size + 6);
    if (law == ControllerKind::Fsmpid) {
      const FuzzyGainScheduler fuzzy;
      for (int i = 0; i < 6; ++i) {
        const ScheduledGains g = fuzzy.evaluate(out.e(i), out.de(i));
        EXPECT_DOUBLE_EQ(out.KP(i), g.KP);
        EXPECT_DOUBLE_EQ(out.dz(i), g.KI * out.e(i));
      }
    }
  }
  settings.rmrc_joint_law = ControllerKind::GjmRmrc;
  EXPECT_THROW(makeController(settings, estimate, steps), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::control
