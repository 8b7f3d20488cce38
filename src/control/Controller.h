// The one controller interface: measured active-joint state in, torque and integral rate out.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "control/Reference.h"
#include "model/DemParameters.h"
#include "model/ReducedDynamics.h"

namespace spacearm::control {

// The desired joint motion an outer law hands the joint law under it, in place of that law's
// references (gjm-rmrc's resolved q_d, dq_d, ddq_d; each size n).
struct DesiredJointMotion {
  Eigen::VectorXd qd, dqd, ddqd;
};

// What a controller may see: the time, the measured active-joint angles and rates, its own
// integral state z, which the simulation integrates from the dz the controller returns, and the
// measured base pose (which only the end-effector laws read: the joint laws act on q alone).
struct ControlInput {
  double t = 0.0;
  Eigen::VectorXd q;                                                  // size n (active joints)
  Eigen::VectorXd dq;                                                 // size n
  Eigen::VectorXd z;                                                  // size integralStateSize()
  Eigen::Quaterniond base_attitude = Eigen::Quaterniond::Identity();  // of the base in G
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  // the base's centre of mass in G, m
  // Set by an outer law: the joint law tracks it instead of sampling its references.
  const DesiredJointMotion* desired = nullptr;
};

// The torque, the integral-state rate, and diagnostics for the trace (all size n unless noted).
struct ControlOutput {
  Eigen::VectorXd tau;  // torque on the active joints, N m
  Eigen::VectorXd dz;   // size integralStateSize()

  Eigen::VectorXd qd, dqd, ddqd;  // reference
  Eigen::VectorXd e, de;          // e = q_d - q, de = dq_d - dq (Eq. 13)
  // S = K_D de + K_P e + z_S, with z_S the first n entries of z (Eq. 14). For ctc, the sliding
  // variable of its error dynamics: K_D = 1, K_P = 2w, K_I = w^2 with z_S = w^2 z'.
  Eigen::VectorXd S;
  // dq_r, ddq_r: the reference velocity and acceleration of the law (Eqs. 19-20). For pid and ctc,
  // which do not use them, the Slotine-Li ones dq_d + K_D^-1 (K_P e + z_S) and
  // ddq_d + K_D^-1 (K_P de + K_I e), so that S = K_D (dq_r - dq) there too.
  Eigen::VectorXd dqr, ddqr;
  // Gains in force; KPN, KDN, alpha are NaN for ctc, which has none.
  Eigen::VectorXd KPN, KDN, alpha, KP, KD, KI;
  // Partial derivatives of the scheduled K_P, K_D with respect to e and de (0 for fixed gains):
  // with them, dK/dt = K_e de + K_de dde along a run, and dS/dt is exact.
  Eigen::VectorXd KP_e, KP_de, KD_e, KD_de;
  // The controller's estimate M*(q) and dM*/dt = sum_k dM*/dq_k dq_k at the measured state
  // (pid does not use them; they are there so that V_M can be evaluated for every law).
  Eigen::MatrixXd Mstar, dMstar;
  // An end-effector law's desired end-effector position in G (size 3), and the one its model
  // computes from the measured base pose and q; empty for the joint laws.
  Eigen::VectorXd ee_desired, ee_model;
  double ee_orientation_error = 0;  // rad, the model's, when the task gives an orientation
  double task_sigma_min = 0;        // the smallest singular value of the task's inverted Jacobian

  // Sizes every member (no reallocation when the sizes are unchanged).
  void resize(int n, int integral_state_size);
};

class Controller {
 public:
  virtual ~Controller() = default;

  virtual std::string name() const = 0;
  virtual int jointCount() const = 0;
  virtual int integralStateSize() const = 0;
  // Throws std::invalid_argument if the input sizes are wrong.
  virtual void evaluate(const ControlInput& in, ControlOutput& out) = 0;
  virtual const std::vector<Reference>& references() const = 0;
  // Whether the law follows an end-effector task (and fills ee_desired, ee_model).
  virtual bool followsTask() const { return false; }
};

// Shared by the laws: references, estimate of the reduced dynamics, and the input checks.
class ModelBasedController : public Controller {
 public:
  int jointCount() const override { return estimate_.activeJointCount(); }
  const std::vector<Reference>& references() const override { return references_; }
  const model::DemParameters& estimate() const { return estimate_; }

 protected:
  // Throws std::invalid_argument unless there is one reference per active joint.
  ModelBasedController(const model::DemParameters& estimate, std::vector<Reference> references);

  // Checks the sizes, resizes out, and fills qd, dqd, ddqd (from in.desired when it is set, else
  // the references at in.t), e, de.
  void beginEvaluation(const ControlInput& in, ControlOutput& out) const;
  // Evaluates M*, C* of the estimate at (q, dq) into dynamics_, and fills out.Mstar, out.dMstar.
  void evaluateEstimate(const ControlInput& in, ControlOutput& out);

  const Eigen::MatrixXd& Cstar() const { return dynamics_.C; }

 private:
  model::DemParameters estimate_;
  std::vector<Reference> references_;
  model::ReducedDynamics dynamics_;
};

}  // namespace spacearm::control
