// gjm-rmrc: the task's joint rates through J*'s damped pseudo-inverse, tracked by a joint law.
#include "control/GjmRmrcController.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace spacearm::control {

EndEffectorPose poseAtRest(const model::ManipulatorParameters& arm, const Eigen::VectorXd& q,
                           const Eigen::Quaterniond& base_attitude) {
  model::GeneralizedJacobian g(arm);
  const Eigen::Matrix3d R = base_attitude.normalized().toRotationMatrix();
  computeGeneralizedJacobian(arm, R, Eigen::Vector3d::Zero(), q, g);
  // C0 moves with the base's position one for one: shift it to the origin.
  computeGeneralizedJacobian(arm, R, -g.p_GC, q, g);
  return EndEffectorPose{g.p_E, g.R_Gi.back()};
}

Eigen::MatrixXd dampedPseudoInverse(const Eigen::MatrixXd& J, double lambda_max, double eps,
                                    double* sigma_min) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  double lambda2 = 0;
  const double smallest = sigma.size() ? sigma(sigma.size() - 1) : 0;
  if (sigma_min) *sigma_min = smallest;
  if (smallest < eps) lambda2 = lambda_max * lambda_max * (1 - (smallest / eps) * (smallest / eps));
  Eigen::VectorXd inv(sigma.size());
  for (int i = 0; i < sigma.size(); ++i) {
    const double d = sigma(i) * sigma(i) + lambda2;
    inv(i) = d > 0 ? sigma(i) / d : 0.0;
  }
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

TaskRates::TaskRates(const GjmRmrcSettings& settings)
    : task_(settings.task), arm_(settings.arm), g_(settings.arm) {
  const int n = arm_.armLinkCount();
  if (n < 1) throw std::invalid_argument("gjm-rmrc: the arm has no joints");
  if (settings.initial_q.size() != n)
    throw std::invalid_argument("gjm-rmrc: one initial joint angle per joint is needed");
  if (!(task_.duration > 0) || !(task_.gain >= 0) || !(task_.damping >= 0))
    throw std::invalid_argument("gjm-rmrc: the task needs duration > 0, gain >= 0, damping >= 0");
  if (task_.mode == TaskMode::Rns && n < task_.dimension() + 3)
    throw std::invalid_argument("gjm-rmrc: rns needs at least " +
                                std::to_string(task_.dimension() + 3) + " joints for a " +
                                std::to_string(task_.dimension()) + "-D task");
  start_ = poseAtRest(arm_, settings.initial_q, settings.initial_base_attitude);
}

Eigen::VectorXd TaskRates::rates(double t, const Eigen::VectorXd& q, const Eigen::Matrix3d& R_G0,
                                 const Eigen::Vector3d& p_G0, Eigen::Vector3d& x_d,
                                 Eigen::Vector3d& x, const Eigen::Vector3d* position_error) {
  computeGeneralizedJacobian(arm_, R_G0, p_G0, q, g_);
  const TaskSample d = sampleTask(task_, start_.p, start_.R, t);
  const int m = task_.dimension();
  x_d = d.x;
  x = g_.p_E;
  Eigen::VectorXd command(m);
  v_d_ = d.v;
  command.head<3>() = d.v + task_.gain * (position_error ? *position_error : d.x - g_.p_E);
  orientation_error_ = 0;
  if (m == 6) {
    const Eigen::Vector3d e_o = orientationError(d.R, g_.R_Gi.back());
    orientation_error_ = e_o.norm();
    command.tail<3>() = d.w + task_.gain * e_o;
  }
  Eigen::MatrixXd J = g_.J_star.topRows(m);
  if (task_.mode == TaskMode::Rmrc)
    return dampedPseudoInverse(J, task_.damping, task_.damping_threshold, &sigma_min_) * command;
  // A has full row rank for a base whose inertia is not zero: the projector onto its null space.
  const Eigen::MatrixXd A = g_.H_b_inv_H_bm.bottomRows(3);
  const int n = static_cast<int>(q.size());
  const Eigen::MatrixXd P =
      Eigen::MatrixXd::Identity(n, n) - A.transpose() * (A * A.transpose()).partialPivLu().solve(A);
  // (J P)^+'s range lies in P's already; P once more removes the rounding of the solve.
  return P * (dampedPseudoInverse(J * P, task_.damping, task_.damping_threshold, &sigma_min_) *
              command);
}

GjmRmrcController::GjmRmrcController(const GjmRmrcSettings& settings,
                                     std::unique_ptr<Controller> joint_law)
    : rates_(settings),
      q0_(settings.initial_q),
      joint_law_(std::move(joint_law)),
      law_size_(joint_law_ ? joint_law_->integralStateSize() : 0) {
  if (!joint_law_ || joint_law_->followsTask())
    throw std::invalid_argument("gjm-rmrc: the joint law must be a joint law of the arm's joints");
  if (settings.arm.armLinkCount() != joint_law_->jointCount())
    throw std::invalid_argument(
        "gjm-rmrc: the arm and the joint law's estimate differ in their joints");
  law_input_.desired = &desired_;
}

void GjmRmrcController::evaluate(const ControlInput& in, ControlOutput& out) {
  const int n = jointCount();
  if (in.q.size() != n || in.dq.size() != n || in.z.size() != law_size_ + n)
    throw std::invalid_argument("controller gjm-rmrc: input sizes do not fit");
  const Eigen::Matrix3d R = in.base_attitude.normalized().toRotationMatrix();
  Eigen::Vector3d x_d, x, scratch_d, scratch;
  desired_.dqd = rates_.rates(in.t, in.q, R, in.base_position, x_d, x);
  const double orientation_error = rates_.orientationErrorAngle();
  const double sigma_min = rates_.sigmaMin();
  // The base's velocity at zero momentum carries the pose along dq for the central difference.
  const Eigen::Matrix<double, 6, 1> xb = model::baseVelocity(rates_.jacobian(), in.dq);
  // About cbrt(eps) s: a central difference's truncation (h^2) and rounding (eps / h) balance
  // there for motions over seconds (docs/tasks.md).
  const double h = 1e-5;  // s
  // x_d - x on either side from its rate at the state, v_d - J* dq: an x of many metres from the
  // origin and its x_d differ in their last bits, which the difference over 2h would magnify.
  const Eigen::Vector3d e_p = x_d - x;
  const Eigen::Vector3d de_p =
      rates_.desiredVelocity() - rates_.jacobian().J_star.topRows<3>() * in.dq;
  const auto advanced = [&](double sign) {
    const Eigen::Vector3d w = sign * h * xb.tail<3>();
    const double angle = w.norm();
    const Eigen::Matrix3d turn = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                           : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d e = e_p + sign * h * de_p;
    return rates_.rates(in.t + sign * h, in.q + sign * h * in.dq, turn * R,
                        in.base_position + sign * h * xb.head<3>(), scratch_d, scratch, &e);
  };
  const Eigen::VectorXd ahead = advanced(1), behind = advanced(-1);
  desired_.ddqd = (ahead - behind) / (2 * h);
  desired_.qd = q0_ + in.z.tail(n);

  law_input_.t = in.t;
  law_input_.q = in.q;
  law_input_.dq = in.dq;
  law_input_.z = in.z.head(law_size_);
  law_input_.base_attitude = in.base_attitude;
  law_input_.base_position = in.base_position;
  joint_law_->evaluate(law_input_, out);
  out.dz.conservativeResize(law_size_ + n);
  out.dz.tail(n) = desired_.dqd;
  out.ee_desired = x_d;
  out.ee_model = x;
  out.ee_orientation_error = orientation_error;
  out.task_sigma_min = sigma_min;
}

}  // namespace spacearm::control
