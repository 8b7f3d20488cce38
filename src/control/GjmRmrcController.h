// Resolved motion rate control through the generalized Jacobian, over a joint law (ctc by default).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "control/Controller.h"
#include "control/EndEffectorTask.h"
#include "model/GeneralizedJacobian.h"
#include "model/ManipulatorParameters.h"

namespace spacearm::control {

// What gjm-rmrc is built from besides its joint law (which holds the DEM estimate and the
// references): the task, the arm as the GJM reads it (the controller's own parameters), and the
// initial joint angles and base attitude (the task's path starts at the end effector's initial
// position, with C0 at the origin as the plant's).
struct GjmRmrcSettings {
  EndEffectorTask task;
  model::ManipulatorParameters arm;
  Eigen::VectorXd initial_q;
  Eigen::Quaterniond initial_base_attitude = Eigen::Quaterniond::Identity();
};

// The end effector's position and orientation at joint angles q and base attitude, with the
// system's centre of mass at the origin of G.
struct EndEffectorPose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};
EndEffectorPose poseAtRest(const model::ManipulatorParameters& arm, const Eigen::VectorXd& q,
                           const Eigen::Quaterniond& base_attitude);

// The damped least-squares pseudo-inverse J^T (J J^T + lambda^2 E)^-1 with the damping only near
// a singularity: lambda^2 = lambda_max^2 (1 - (sigma_min / eps)^2) when sigma_min < eps, else 0
// (Nakamura and Hanafusa 1986; Wampler 1986). `sigma_min`, when given, receives sigma_min.
Eigen::MatrixXd dampedPseudoInverse(const Eigen::MatrixXd& J, double lambda_max, double eps,
                                    double* sigma_min = nullptr);

// The desired joint rates of the task at (t, q, base pose), with zero momentum:
//   rmrc: dq_d = J*^+ (v_d + K_x e_x)
//   rns:  dq_d = (J* P)^+ (v_d + K_x e_x),  P = E - A^+ A,  A = the angular rows of H_b^-1 H_bm
// (w_0 = -A dq: P's range is the reaction null space, where the base does not turn), with J* of
// the task's rows (3 for a position, 6 with an orientation) and e_x = [x_d - x; e_o].
class TaskRates {
 public:
  TaskRates(const GjmRmrcSettings& settings);
  // Fills g at the pose and returns dq_d; x_d and x are the desired and the model's EE position.
  // `position_error`, when given, stands for x_d - x in the command (see GjmRmrcController).
  Eigen::VectorXd rates(double t, const Eigen::VectorXd& q, const Eigen::Matrix3d& R_G0,
                        const Eigen::Vector3d& p_G0, Eigen::Vector3d& x_d, Eigen::Vector3d& x,
                        const Eigen::Vector3d* position_error = nullptr);
  // The desired EE velocity of the latest rates(), m/s in G.
  const Eigen::Vector3d& desiredVelocity() const { return v_d_; }
  // |e_o| of the latest rates() (0 for a position task), rad.
  double orientationErrorAngle() const { return orientation_error_; }
  // The smallest singular value of the matrix the latest rates() inverted (J*, or J* P for rns):
  // below the task's damping threshold the damping acts and the end effector leaves its path.
  double sigmaMin() const { return sigma_min_; }
  const model::GeneralizedJacobian& jacobian() const { return g_; }
  const EndEffectorPose& start() const { return start_; }

 private:
  EndEffectorTask task_;
  model::ManipulatorParameters arm_;
  EndEffectorPose start_;
  model::GeneralizedJacobian g_;
  double orientation_error_ = 0;
  double sigma_min_ = 0;
  Eigen::Vector3d v_d_ = Eigen::Vector3d::Zero();
};

// gjm-rmrc: the task's dq_d from TaskRates, q_d = q(0) + int dq_d in the integral state, ddq_d
// by a central difference of dq_d along the measured motion (the state advanced by +-h with the
// base's velocity from zero momentum), then a joint law on (q_d, dq_d, ddq_d) handed to it as its
// desired motion: ctc by default,
//   tau = M* (ddq_d + 3w de + 3w^2 e + w^3 z') + C* dq,  dz' = e,  e = q_d - q,
// or fsmpid, smpid, pid, fsmpid-literal with their own gains and diagnostics (docs/tasks.md).
// z = [the joint law's z; q_d - q(0) (n)]. Its joints and references are the joint law's (whose
// references' breakpoints the simulation steps to); M*, C* are the joint law's to evaluate.
class GjmRmrcController : public Controller {
 public:
  // Throws std::invalid_argument unless `joint_law` is a joint law of the arm's joints.
  GjmRmrcController(const GjmRmrcSettings& settings, std::unique_ptr<Controller> joint_law);

  std::string name() const override { return "gjm-rmrc"; }
  int jointCount() const override { return joint_law_->jointCount(); }
  int integralStateSize() const override { return law_size_ + jointCount(); }
  const std::vector<Reference>& references() const override { return joint_law_->references(); }
  void evaluate(const ControlInput& in, ControlOutput& out) override;
  bool followsTask() const override { return true; }
  const Controller& jointLaw() const { return *joint_law_; }

 private:
  TaskRates rates_;
  Eigen::VectorXd q0_;
  std::unique_ptr<Controller> joint_law_;
  int law_size_;
  DesiredJointMotion desired_;  // what the joint law tracks
  ControlInput law_input_;      // the measured state, the joint law's z and desired_
};

}  // namespace spacearm::control
