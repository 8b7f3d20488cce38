// The computed-torque baseline on the reduced model: error poles placed at (s + w)^3.
#pragma once

#include <string>
#include <vector>

#include "control/Controller.h"

namespace spacearm::control {

struct ComputedTorqueParameters {
  double omega = 4.5;               // w, rad/s: the triple pole of the error dynamics
  std::vector<double> joint_omega;  // per active joint (empty: `omega` for each)
};

// Per joint i with its own w_i (w below):
// tau = M* (ddq_d + 3w de + 3w^2 e + w^3 z') + C* dq, dz' = e (z' = int e), so that on an exact
// model e''' + 3w e'' + 3w^2 e' + w^3 e = 0. Diagnostics: S = de + 2w e + w^2 z', which obeys
// dS/dt = -w S on an exact model (reported gains K_D = 1, K_P = 2w, K_I = w^2).
// The law's commanded acceleration ddq_d + 3w de + 3w^2 e + w^3 z' (into `command`), from the
// errors and desired acceleration already in `out`.
void computedTorqueCommand(const Eigen::VectorXd& omega,
                           const Eigen::Ref<const Eigen::VectorXd>& zi, const ControlOutput& out,
                           Eigen::VectorXd& command);
// The diagnostics above (S, K_D, K_P, K_I, dq_r, ddq_r; no fuzzy gains): shared by every law that
// runs computed torque, so that their figures read alike.
void writeComputedTorqueDiagnostics(const Eigen::VectorXd& omega,
                                    const Eigen::Ref<const Eigen::VectorXd>& zi,
                                    ControlOutput& out);

class ComputedTorqueController : public ModelBasedController {
 public:
  ComputedTorqueController(const model::DemParameters& estimate, std::vector<Reference> references,
                           const ComputedTorqueParameters& parameters = {});

  std::string name() const override { return "ctc"; }
  int integralStateSize() const override { return jointCount(); }
  void evaluate(const ControlInput& in, ControlOutput& out) override;

 private:
  Eigen::VectorXd omega_;    // w per active joint
  Eigen::VectorXd command_;  // the commanded acceleration
};

}  // namespace spacearm::control
