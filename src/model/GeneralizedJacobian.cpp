// The free-floating system's pose, base Jacobian and momentum rows, and the GJM from them.
#include "model/GeneralizedJacobian.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <limits>

#include "model/DemKinematics.h"

namespace spacearm::model {

GeneralizedJacobian::GeneralizedJacobian(const ManipulatorParameters& p) {
  const std::size_t nb = p.bodies.size();
  const int n = p.armLinkCount();
  R_Gi.assign(nb, Eigen::Matrix3d::Identity());
  for (auto* v : {&p_Ci, &p_Ji, &k_Ji}) v->assign(nb, Eigen::Vector3d::Zero());
  J_b.setZero();
  H_b.setZero();
  for (auto* J : {&J_m, &H_bm, &H_b_inv_H_bm, &J_star}) J->setZero(6, n);
}

namespace {

// Body poses outward from the base: joint J_{i+1} is R_{i-1} past C_{i-1} and L_i before C_i.
void computePose(const ManipulatorParameters& p, const Eigen::Matrix3d& R_G0,
                 const Eigen::Vector3d& p_G0, const Eigen::Ref<const Eigen::VectorXd>& q,
                 GeneralizedJacobian& g) {
  g.R_Gi[0] = R_G0;
  g.p_Ci[0] = p_G0;
  double mass = p.bodies[0].mass;
  g.p_GC = mass * p_G0;
  for (std::size_t i = 1; i < p.bodies.size(); ++i) {
    const Eigen::Vector3d& axis = p.joint_axes[i - 1];
    g.k_Ji[i] = g.R_Gi[i - 1] * axis;
    g.p_Ji[i] = g.p_Ci[i - 1] + g.R_Gi[i - 1] * p.bodies[i - 1].R;
    g.R_Gi[i] = g.R_Gi[i - 1] * Eigen::AngleAxisd(q(i - 1), axis).toRotationMatrix();
    g.p_Ci[i] = g.p_Ji[i] + g.R_Gi[i] * p.bodies[i].L;
    mass += p.bodies[i].mass;
    g.p_GC += p.bodies[i].mass * g.p_Ci[i];
  }
  g.p_GC /= mass;
  g.p_E = g.p_Ci.back() + g.R_Gi.back() * p.bodies.back().R;
}

// The base rows of the mass matrix in the speeds [v_0; w_0; dq]: H = sum m Jv^T Jv + Jw^T I Jw,
// of which the rows of v_0 are the linear momentum and those of w_0 the angular momentum about
// C_1 (each body's Jacobian of v_Ci is [E, -[p_Ci - p_C1]x, k_j x (p_Ci - p_Jj) for j <= i]).
void computeMomentumRows(const ManipulatorParameters& p, GeneralizedJacobian& g) {
  const int n = p.armLinkCount();
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jv(3, 6 + n), Jw(3, 6 + n);
  Eigen::Matrix<double, 6, Eigen::Dynamic> H_top = Eigen::MatrixXd::Zero(6, 6 + n);
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    Jv.setZero();
    Jw.setZero();
    Jv.leftCols<3>().setIdentity();
    Jv.middleCols<3>(3) = -cross(g.p_Ci[i] - g.p_Ci[0]);
    Jw.middleCols<3>(3).setIdentity();
    for (std::size_t j = 1; j <= i; ++j) {
      Jv.col(5 + j) = g.k_Ji[j].cross(g.p_Ci[i] - g.p_Ji[j]);
      Jw.col(5 + j) = g.k_Ji[j];
    }
    const Eigen::Matrix3d I_G = g.R_Gi[i] * p.bodies[i].inertia * g.R_Gi[i].transpose();
    H_top.noalias() += p.bodies[i].mass * Jv.leftCols<6>().transpose() * Jv;
    H_top.noalias() += Jw.leftCols<6>().transpose() * I_G * Jw;
  }
  g.H_b = H_top.leftCols<6>();
  g.H_bm = H_top.rightCols(n);
}

}  // namespace

void computeGeneralizedJacobian(const ManipulatorParameters& p, const Eigen::Matrix3d& R_G0,
                                const Eigen::Vector3d& p_G0,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                GeneralizedJacobian& g) {
  computePose(p, R_G0, p_G0, q, g);
  computeMomentumRows(p, g);
  const int n = p.armLinkCount();
  g.J_b.setIdentity();
  g.J_b.topRightCorner<3, 3>() = -cross(g.p_E - g.p_Ci[0]);
  for (int j = 1; j <= n; ++j) {
    g.J_m.col(j - 1) << g.k_Ji[j].cross(g.p_E - g.p_Ji[j]), g.k_Ji[j];
  }
  // H_b is the whole system's spatial inertia about C_1: positive definite for any pose.
  g.H_b_inv_H_bm = g.H_b.partialPivLu().solve(g.H_bm);
  g.J_star = g.J_m - g.J_b * g.H_b_inv_H_bm;
}

Eigen::Matrix<double, 6, 1> baseVelocity(const GeneralizedJacobian& g,
                                         const Eigen::Ref<const Eigen::VectorXd>& dq,
                                         const Eigen::Vector3d& P, const Eigen::Vector3d& L_C) {
  Eigen::Matrix<double, 6, 1> h;
  h << P, L_C + (g.p_GC - g.p_Ci[0]).cross(P);  // the angular momentum about C_1
  return g.H_b.partialPivLu().solve(h) - g.H_b_inv_H_bm * dq;
}

Eigen::Matrix<double, 6, 1> endEffectorVelocity(const GeneralizedJacobian& g,
                                                const Eigen::Ref<const Eigen::VectorXd>& dq,
                                                const Eigen::Vector3d& P,
                                                const Eigen::Vector3d& L_C) {
  return g.J_b * baseVelocity(g, dq, P, L_C) + g.J_m * dq;
}

JacobianConditioning conditioning(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  JacobianConditioning c;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  c.singular_values = svd.singularValues();
  if (c.singular_values.size() == 0) return c;
  const double smallest = c.singular_values.tail<1>()(0);
  c.condition_number =
      smallest > 0 ? c.singular_values(0) / smallest : std::numeric_limits<double>::infinity();
  c.manipulability = c.singular_values.prod();
  return c;
}

}  // namespace spacearm::model
