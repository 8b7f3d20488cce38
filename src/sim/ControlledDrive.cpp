// The closed-loop drive: a controller, continuous or zero-order hold, plus disturbances.
#include "sim/ControlledDrive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace spacearm::sim {

namespace {

void sortUnique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

ControlledDrive::ControlledDrive(std::unique_ptr<control::Controller> controller,
                                 std::vector<std::vector<TorqueStep>> disturbances,
                                 std::optional<SamplingSettings> sampling)
    : controller_(std::move(controller)),
      disturbances_(std::move(disturbances)),
      sampling_(sampling) {
  if (!controller_) throw std::invalid_argument("ControlledDrive: a controller is required");
  if (static_cast<int>(disturbances_.size()) > controller_->jointCount())
    throw std::invalid_argument("ControlledDrive: more disturbance lists than active joints");
  for (const auto& r : controller_->references())
    for (const auto& edge : r.edges()) reference_edges_.push_back(edge.time);
  sortUnique(reference_edges_);
  if (sampling_) {
    if (!(sampling_->rate > 0) || !std::isfinite(sampling_->rate))
      throw std::invalid_argument("ControlledDrive: the sampling rate must be positive");
    if (!(sampling_->horizon >= 0) || !std::isfinite(sampling_->horizon))
      throw std::invalid_argument("ControlledDrive: the sampling horizon must be >= 0");
    // k / rate rather than accumulated sums, so that the instants do not drift.
    for (long k = 0;; ++k) {
      const double t = static_cast<double>(k) / sampling_->rate;
      if (t >= sampling_->horizon && k > 0) break;
      sample_times_.push_back(t);
    }
  }
}

int ControlledDrive::auxiliaryStateSize() const {
  return controller_->integralStateSize();
}

std::vector<double> ControlledDrive::breakpoints() const {
  std::vector<double> times = sampling_ ? sample_times_ : reference_edges_;
  for (const auto& joint : disturbances_)
    for (const auto& step : joint) times.push_back(step.start);
  sortUnique(times);
  return times;
}

Eigen::VectorXd ControlledDrive::disturbance(int n, double epoch) const {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n && k < static_cast<int>(disturbances_.size()); ++k)
    for (const auto& step : disturbances_[k])
      if (step.start <= epoch) d(k) += step.value;
  return d;
}

double ControlledDrive::controlTime(const plant::DriveInput& in) const {
  // Disturbance starts do not move the reference, so only the reference edges matter here.
  const auto next = std::upper_bound(reference_edges_.begin(), reference_edges_.end(), in.epoch);
  if (next != reference_edges_.end() && in.t >= *next)
    return std::nextafter(*next, -std::numeric_limits<double>::infinity());
  return in.t;
}

long ControlledDrive::sampleIndex(double epoch) const {
  return static_cast<long>(std::upper_bound(sample_times_.begin(), sample_times_.end(), epoch) -
                           sample_times_.begin()) -
         1;
}

void ControlledDrive::evaluateController(const plant::DriveInput& in) const {
  if (!sampling_) {
    input_.t = controlTime(in);
  } else {
    const long k = sampleIndex(in.epoch);
    const bool at_sample = k >= 0 && in.t == in.epoch && sample_times_[k] == in.epoch;
    if (!at_sample) {
      if (held_sample_ != k || k < 0)
        throw std::logic_error(
            "ControlledDrive: sampled mode was not evaluated at the sample instant before t = " +
            std::to_string(in.t));
      return;  // hold
    }
    input_.t = in.t;
    held_sample_ = k;
  }
  // The same input again (a recorded state after the integrator's own evaluation there, or
  // torques, diagnostics and forces asked for at one state): the laws are functions of their input.
  if (evaluated_ && input_.t == evaluated_t_ && input_.q == in.q && input_.dq == in.dq &&
      input_.z == in.z)
    return;
  input_.q = in.q;
  input_.dq = in.dq;
  input_.z = in.z;
  controller_->evaluate(input_, last_);
  evaluated_ = true;
  evaluated_t_ = input_.t;
}

void ControlledDrive::evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                               Eigen::VectorXd& dz) const {
  evaluateController(in);
  tau = last_.tau + disturbance(static_cast<int>(in.q.size()), in.epoch);
  dz = last_.dz;  // sampled mode: K_I e held too, i.e. z integrates by forward Euler
}

DriveEvaluation ControlledDrive::evaluateAt(const plant::DriveInput& in) const {
  evaluateController(in);
  DriveEvaluation r;
  r.control = last_;
  r.disturbance = disturbance(static_cast<int>(in.q.size()), in.epoch);
  r.tau = r.control.tau + r.disturbance;
  return r;
}

}  // namespace spacearm::sim
