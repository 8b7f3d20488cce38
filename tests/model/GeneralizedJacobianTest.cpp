// The GJM against the planar 2-link closed form of docs/generalized-jacobian.md, and the base
// speeds it implies against momentum computed from finite differences of the pose.
#include "model/GeneralizedJacobian.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace spacearm::model {
namespace {

// docs/generalized-jacobian.md, "The paper's arm by hand": with phi = (theta_0, theta_0 + q_1,
// theta_0 + q_1 + q_2), p_E - p_C = sum_k w_k e(phi_k) and L_C = 1^T A dphi,
// A_kl = D_kl cos(phi_k - phi_l), for Table 4's numbers.
constexpr double kW[3] = {1.0 / 3, 3.0 / 4, 11.0 / 12};
constexpr double kD[3][3] = {
    {11.0 / 15, 1.0 / 2, 1.0 / 6}, {1.0 / 2, 39.0 / 40, 3.0 / 8}, {1.0 / 6, 3.0 / 8, 37.0 / 120}};

// The rows (v_x, v_y, w_z) of the planar arm's GJM at base angle theta0 and joint angles q.
Eigen::Matrix<double, 3, 2> planarClosedForm(double theta0, double q1, double q2) {
  const double phi[3] = {theta0, theta0 + q1, theta0 + q1 + q2};
  Eigen::Matrix3d A;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) A(k, l) = kD[k][l] * std::cos(phi[k] - phi[l]);
  Eigen::Matrix<double, 3, 2> T;  // dphi = 1 dtheta_0 + T dq
  T << 0, 0, 1, 0, 1, 1;
  const Eigen::Vector3d one = Eigen::Vector3d::Ones();
  // Zero angular momentum about C: dtheta_0 = -(1^T A T dq) / (1^T A 1).
  const Eigen::RowVector2d base_rate = -(one.transpose() * A * T) / (one.transpose() * A * one);
  const Eigen::Matrix<double, 3, 2> dphi = one * base_rate + T;
  Eigen::Matrix<double, 3, 2> J = Eigen::Matrix<double, 3, 2>::Zero();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e_perp(-std::sin(phi[k]), std::cos(phi[k]));
    J.topRows<2>() += kW[k] * e_perp * dphi.row(k);
  }
  J.row(2) = dphi.row(2);
  return J;
}

TEST(GeneralizedJacobian, PlanarTwoLinkMatchesTheClosedFormEntryForEntry) {
  const ManipulatorParameters p = table4();
  GeneralizedJacobian g(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 20; ++trial) {
    const double theta0 = angle(rng), q1 = angle(rng), q2 = angle(rng);
    const Eigen::Matrix3d R0 = Eigen::AngleAxisd(theta0, Eigen::Vector3d::UnitZ()).matrix();
    computeGeneralizedJacobian(p, R0, Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector2d(q1, q2), g);
    const Eigen::Matrix<double, 3, 2> expected = planarClosedForm(theta0, q1, q2);
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(g.J_star(0, c), expected(0, c), 1e-13);
      EXPECT_NEAR(g.J_star(1, c), expected(1, c), 1e-13);
      EXPECT_NEAR(g.J_star(5, c), expected(2, c), 1e-13);
      for (int r : {2, 3, 4}) EXPECT_NEAR(g.J_star(r, c), 0.0, 1e-14);  // out of the plane
    }
  }
}

TEST(GeneralizedJacobian, PlanarTwoLinkAtZeroAnglesByHand) {
  // At q = 0 the arm is straight: A = D, 1^T D 1 = 4.1 (the inertia about C: 4 (1/2)^2 +
  // (1/2)^2 + (3/2)^2 + 0.6), 1^T D T = (2.7, 0.85), so the base turns at -(2.7, 0.85) dq / 4.1
  // and v_y = sum_k w_k dphi_k with sum_k w_k = 2, the reach.
  GeneralizedJacobian g(table4());
  computeGeneralizedJacobian(table4(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                             Eigen::Vector2d::Zero(), g);
  const double b1 = -2.7 / 4.1, b2 = -0.85 / 4.1;
  EXPECT_NEAR(g.J_star(1, 0), 2.0 * b1 + 3.0 / 4 + 11.0 / 12, 1e-14);
  EXPECT_NEAR(g.J_star(1, 1), 2.0 * b2 + 11.0 / 12, 1e-14);
  EXPECT_NEAR(g.J_star(5, 0), b1 + 1, 1e-14);
  EXPECT_NEAR(g.J_star(5, 1), b2 + 1, 1e-14);
  EXPECT_NEAR(g.J_star(0, 0), 0.0, 1e-14);  // straight along x: no v_x
  // A 6 x 2 planar J*: two singular values, their product sqrt(det(J^T J)).
  const JacobianConditioning c = conditioning(g.J_star);
  ASSERT_EQ(c.singular_values.size(), 2);
  const Eigen::Matrix2d JtJ = g.J_star.transpose() * g.J_star;
  EXPECT_NEAR(c.manipulability, std::sqrt(JtJ.determinant()), 1e-13);
  EXPECT_NEAR(c.condition_number, c.singular_values(0) / c.singular_values(1), 1e-12);
}

TEST(GeneralizedJacobian, ASquareJacobianIsConditionedThroughItsDeterminant) {
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Identity();
  J(0, 0) = 4;
  J(5, 5) = 0.5;
  J(1, 2) = 3;
  const JacobianConditioning c = conditioning(J);
  EXPECT_NEAR(c.manipulability, std::abs(J.determinant()), 1e-13);
  EXPECT_EQ(c.singular_values.size(), 6);
  J.row(5).setZero();  // a singular pose
  EXPECT_TRUE(std::isinf(conditioning(J).condition_number));
  EXPECT_EQ(conditioning(J).manipulability, 0.0);
}

Eigen::Vector3d vee(const Eigen::Matrix3d& W) {
  return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

// A spatial 4-joint arm with offsets and full inertia tensors, so no term can vanish by symmetry.
ManipulatorParameters spatialArm() {
  ManipulatorParameters p = planarChain(4);
  p.joint_axes = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                  Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d::UnitX()};
  p.bodies[0].R = Eigen::Vector3d(0.4, 0.1, 0.3);
  for (std::size_t i = 1; i < p.bodies.size(); ++i) {
    p.bodies[i].L = Eigen::Vector3d(0.3, 0.05 * i, -0.1);
    p.bodies[i].R = Eigen::Vector3d(0.4, -0.1, 0.02 * i);
    p.bodies[i].mass = 0.5 + i;
    p.bodies[i].inertia << 0.2, 0.01, -0.02, 0.01, 0.15, 0.03, -0.02, 0.03, 0.1;
  }
  return p;
}

// (c) With the base speeds from -H_b^-1 H_bm dq, the momentum is zero: each body's velocity and
// angular velocity taken by central differences of the poses along (x_b, dq), not from H.
TEST(GeneralizedJacobian, BaseSpeedsFromTheGjmLeaveZeroMomentum) {
  for (const ManipulatorParameters& p : {table4(), spatialArm()}) {
    const int n = p.armLinkCount();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const Eigen::Matrix3d R0 =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    const Eigen::Vector3d p0(0.1, 0.2, -0.3);
    Eigen::VectorXd q(n), dq(n);
    for (int k = 0; k < n; ++k) q(k) = 2 * u(rng), dq(k) = u(rng);
    GeneralizedJacobian g(p), ahead(p), behind(p);
    computeGeneralizedJacobian(p, R0, p0, q, g);
    const Eigen::Matrix<double, 6, 1> xb = baseVelocity(g, dq);
    const double h = 1e-5;
    auto at = [&](double t, GeneralizedJacobian& out) {
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(xb.tail<3>().norm() * t, xb.tail<3>().normalized()).matrix() * R0;
      computeGeneralizedJacobian(p, R, p0 + t * xb.head<3>(), q + t * dq, out);
    };
    at(h, ahead);
    at(-h, behind);
    Eigen::Vector3d P = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero(), scale = P;
    for (std::size_t i = 0; i < p.bodies.size(); ++i) {
      const Eigen::Vector3d v = (ahead.p_Ci[i] - behind.p_Ci[i]) / (2 * h);
      const Eigen::Vector3d w =
          vee((ahead.R_Gi[i] - behind.R_Gi[i]) / (2 * h) * g.R_Gi[i].transpose());
      const Eigen::Matrix3d I_G = g.R_Gi[i] * p.bodies[i].inertia * g.R_Gi[i].transpose();
      P += p.bodies[i].mass * v;
      L += I_G * w + p.bodies[i].mass * (g.p_Ci[i] - g.p_GC).cross(v);
      scale += p.bodies[i].mass * v.cwiseAbs();
    }
    EXPECT_LT(P.norm(), 1e-8 * scale.norm());
    EXPECT_LT(L.norm(), 1e-8 * scale.norm());
    // And the end effector moves as J* dq says.
    const Eigen::Vector3d v_E = (ahead.p_E - behind.p_E) / (2 * h);
    EXPECT_LT((v_E - g.J_star.topRows<3>() * dq).norm(), 1e-8 * v_E.norm());
  }
}

// A given momentum adds J_b H_b^-1 h: the speeds reproduce P and L_C through the momentum rows.
TEST(GeneralizedJacobian, AGivenMomentumIsReproduced) {
  const ManipulatorParameters p = spatialArm();
  GeneralizedJacobian g(p);
  const Eigen::Vector4d q(0.3, -0.8, 1.1, 0.4), dq(0.5, -0.2, 0.1, 0.7);
  computeGeneralizedJacobian(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), q, g);
  const Eigen::Vector3d P(1, -2, 0.5), L_C(0.3, 0.2, -0.4);
  const Eigen::Matrix<double, 6, 1> h = g.H_b * baseVelocity(g, dq, P, L_C) + g.H_bm * dq;
  EXPECT_LT((h.head<3>() - P).norm(), 1e-12);
  EXPECT_LT((h.tail<3>() - (L_C + (g.p_GC - g.p_Ci[0]).cross(P))).norm(), 1e-12);
  const Eigen::Matrix<double, 6, 1> drift = endEffectorVelocity(g, dq, P, L_C) - g.J_star * dq;
  EXPECT_LT((drift - g.J_b * g.H_b.inverse() * h).norm(), 1e-12);
}

}  // namespace
}  // namespace spacearm::model
