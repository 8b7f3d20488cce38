// The common part of the laws: input checks, reference sampling, the estimated M*, C*.
#include "control/Controller.h"

#include <stdexcept>
#include <utility>

namespace spacearm::control {

void ControlOutput::resize(int n, int integral_state_size) {
  for (Eigen::VectorXd* v :
       {&tau, &qd, &dqd, &ddqd, &e, &de, &S, &dqr, &ddqr, &KPN, &KDN, &alpha, &KP, &KD, &KI})
    v->resize(n);
  for (Eigen::VectorXd* v : {&KP_e, &KP_de, &KD_e, &KD_de}) v->setZero(n);
  dz.resize(integral_state_size);
  Mstar.resize(n, n);
  dMstar.resize(n, n);
}

ModelBasedController::ModelBasedController(const model::DemParameters& estimate,
                                           std::vector<Reference> references)
    : estimate_(estimate), references_(std::move(references)), dynamics_(estimate_) {
  if (static_cast<int>(references_.size()) != estimate_.activeJointCount())
    throw std::invalid_argument("controller: " + std::to_string(references_.size()) +
                                " references given for " +
                                std::to_string(estimate_.activeJointCount()) + " active joints");
}

void ModelBasedController::beginEvaluation(const ControlInput& in, ControlOutput& out) const {
  const int n = jointCount();
  if (in.q.size() != n || in.dq.size() != n || in.z.size() != integralStateSize())
    throw std::invalid_argument(
        "controller " + name() + ": input sizes q " + std::to_string(in.q.size()) + ", dq " +
        std::to_string(in.dq.size()) + ", z " + std::to_string(in.z.size()) + " do not fit");
  out.resize(n, integralStateSize());
  // The outer law's desired motion when it gives one, else the joints' own references.
  if (const DesiredJointMotion* d = in.desired) {
    if (d->qd.size() != n || d->dqd.size() != n || d->ddqd.size() != n)
      throw std::invalid_argument("controller " + name() + ": the desired motion does not fit");
    out.qd = d->qd;
    out.dqd = d->dqd;
    out.ddqd = d->ddqd;
  } else {
    for (int i = 0; i < n; ++i) {
      const ReferenceSample r = references_[i].at(in.t);
      out.qd(i) = r.qd;
      out.dqd(i) = r.dqd;
      out.ddqd(i) = r.ddqd;
    }
  }
  out.e = out.qd - in.q;
  out.de = out.dqd - in.dq;
}

void ModelBasedController::evaluateEstimate(const ControlInput& in, ControlOutput& out) {
  model::computeReducedDynamics(estimate_, in.q, in.dq, dynamics_);
  out.Mstar = dynamics_.M;
  out.dMstar.setZero();
  for (int k = 0; k < jointCount(); ++k) out.dMstar += dynamics_.dM[k] * in.dq(k);
}

}  // namespace spacearm::control
