// Gains given per active joint: each joint's torque for a given error, worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "control/ControllerFactory.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "model/ReducedDynamics.h"

namespace spacearm::control {
namespace {

// Steps at t = 0 to 0.4 and -0.3 rad: at t = 1, q_d = (0.4, -0.3), dq_d = ddq_d = 0.
std::vector<Reference> steps() {
  return {StepReference{0.4, 0.0, 0.0}, StepReference{-0.3, 0.0, 0.0}};
}

ControlOutput evaluateAt(const ControllerSettings& settings, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& dq, const Eigen::Vector2d& z) {
  const auto c = makeController(settings, model::mapToDem(model::table4()), steps());
  ControlInput in;
  in.t = 1.0;
  in.q = q;
  in.dq = dq;
  in.z = z;
  ControlOutput out;
  c->evaluate(in, out);
  return out;
}

const Eigen::Vector2d kQ(0.1, 0.2), kDq(0.5, -0.25), kZ(0.02, -0.03);
// e = q_d - q = (0.3, -0.5), de = -dq = (-0.5, 0.25).
const Eigen::Vector2d kE(0.3, -0.5), kDe(-0.5, 0.25);

// Joint 2: ranges [0, 10] x [1, 3], K'_p = 0.2, K'_d = 0.5, alpha = 2, scale 3:
//   K_P = 3 * 2 = 6, K_D = 3 * 2 = 6, K_I = 3 * (2^2 / (2 * 2)) = 3.
// Joint 3: ranges [4, 12] x [2, 6], K'_p = 1, K'_d = 0, alpha = 4, scale 1:
//   K_P = 12, K_D = 2, K_I = 144 / 8 = 18.
FixedGainParameters perJointGains() {
  FixedGainParameters g;
  g.joint_ranges = {GainRanges{0, 10, 1, 3}, GainRanges{4, 12, 2, 6}};
  g.joint_normalized = {NormalizedGains{0.2, 0.5, 2.0}, NormalizedGains{1.0, 0.0, 4.0}};
  g.joint_scale = {3.0, 1.0};
  return g;
}

TEST(PerJointGains, PidTorqueIsEachJointsOwnPid) {
  ControllerSettings s;
  s.kind = ControllerKind::Pid;
  s.pid.gains = perJointGains();
  const ControlOutput out = evaluateAt(s, kQ, kDq, kZ);
  // tau_j = K_Dj de_j + K_Pj e_j + z_j, dz_j = K_Ij e_j.
  EXPECT_NEAR(out.tau(0), 6 * -0.5 + 6 * 0.3 + 0.02, 1e-12);    // -1.18
  EXPECT_NEAR(out.tau(1), 2 * 0.25 + 12 * -0.5 - 0.03, 1e-12);  // -5.53
  EXPECT_NEAR(out.dz(0), 3 * 0.3, 1e-12);
  EXPECT_NEAR(out.dz(1), 18 * -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(out.KI(1), 18.0);
  EXPECT_DOUBLE_EQ(out.alpha(1), 4.0);
}

TEST(PerJointGains, SmpidTorqueHasEachJointsGainsAndRobustTerm) {
  ControllerSettings s;
  s.kind = ControllerKind::Smpid;
  s.smpid = perJointGains();
  s.sliding_mode.joint_k1 = {2.0, 0.5};
  s.sliding_mode.joint_k2 = {0.1, 4.0};
  s.sliding_mode.joint_delta = {10.0, 0.05};
  const ControlOutput out = evaluateAt(s, kQ, kDq, kZ);
  const Eigen::Vector2d KP(6, 12), KD(6, 2), KI(3, 18);
  // S = K_D de + K_P e + z = (-3 + 1.8 + 0.02, 0.5 - 6 - 0.03) = (-1.18, -5.53).
  const Eigen::Vector2d S(-1.18, -5.53);
  EXPECT_NEAR(out.S(0), S(0), 1e-12);
  EXPECT_NEAR(out.S(1), S(1), 1e-12);
  const Eigen::Vector2d dqr = (KP.cwiseProduct(kE) + kZ).cwiseQuotient(KD);
  const Eigen::Vector2d ddqr = (KP.cwiseProduct(kDe) + KI.cwiseProduct(kE)).cwiseQuotient(KD);
  const model::DemParameters dem = model::mapToDem(model::table4());
  model::ReducedDynamics r(dem);
  model::computeReducedDynamics(dem, kQ, kDq, r);
  // The robust term: joint 2 inside its boundary layer (sat(-1.18 / 10) = -0.118), joint 3
  // outside it (sat = -1).
  const Eigen::Vector2d robust(2.0 * S(0) + 0.1 * (S(0) / 10.0), 0.5 * S(1) + 4.0 * -1.0);
  const Eigen::Vector2d tau = r.M * ddqr + r.C * dqr + robust;
  EXPECT_NEAR(out.tau(0), tau(0), 1e-12);
  EXPECT_NEAR(out.tau(1), tau(1), 1e-12);
}

TEST(PerJointGains, CtcPlacesEachJointsPolesAtItsOwnOmega) {
  ControllerSettings s;
  s.kind = ControllerKind::Ctc;
  s.ctc.joint_omega = {2.0, 5.0};
  const ControlOutput out = evaluateAt(s, kQ, kDq, kZ);
  // command_j = 3 w de + 3 w^2 e + w^3 z': (-3 + 3.6 + 0.16, 3.75 - 37.5 - 3.75).
  const Eigen::Vector2d command(-3.0 + 3.6 + 0.16, 3.75 - 37.5 - 3.75);
  const model::DemParameters dem = model::mapToDem(model::table4());
  model::ReducedDynamics r(dem);
  model::computeReducedDynamics(dem, kQ, kDq, r);
  const Eigen::Vector2d tau = r.M * command + r.C * kDq;
  EXPECT_NEAR(out.tau(0), tau(0), 1e-12);
  EXPECT_NEAR(out.tau(1), tau(1), 1e-12);
  EXPECT_DOUBLE_EQ(out.KP(1), 10.0);
  EXPECT_DOUBLE_EQ(out.KI(0), 4.0);
}

TEST(PerJointGains, FsmpidSchedulesEachJointInItsOwnRanges) {
  ControllerSettings s;
  s.kind = ControllerKind::Fsmpid;
  s.fuzzy.joint_ranges = {GainRanges{4, 12, 2, 6}, GainRanges{40, 120, 20, 60}};
  const ControlOutput out = evaluateAt(s, kQ, kDq, kZ);
  // The same law of the map per joint: joint 3's K'_p, K'_d mapped over its own ranges.
  const ScheduledGains g = FuzzyGainScheduler(s.fuzzy.ofJoint(1)).evaluate(kE(1), kDe(1));
  EXPECT_NEAR(out.KP(1), 40 + 80 * out.KPN(1), 1e-12);
  EXPECT_NEAR(out.KD(1), 20 + 40 * out.KDN(1), 1e-12);
  EXPECT_DOUBLE_EQ(out.KPN(1), g.KPN);
  EXPECT_NEAR(out.KP(0), 4 + 8 * out.KPN(0), 1e-12);
}

TEST(PerJointGains, AListOfTheWrongLengthIsRefused) {
  ControllerSettings s;
  s.kind = ControllerKind::Pid;
  s.pid.gains.joint_scale = {1.0, 2.0, 3.0};
  EXPECT_THROW(evaluateAt(s, kQ, kDq, kZ), std::invalid_argument);
  s.kind = ControllerKind::Ctc;
  s.ctc.joint_omega = {1.0};
  EXPECT_THROW(evaluateAt(s, kQ, kDq, kZ), std::invalid_argument);
}

}  // namespace
}  // namespace spacearm::control
