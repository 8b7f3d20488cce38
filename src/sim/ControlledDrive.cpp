// The closed-loop drive: a controller, continuous or zero-order hold, plus disturbances.
#include "sim/ControlledDrive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/Trace.h"

namespace spacearm::sim {

namespace {

constexpr double kClampRamp = 0.05;  // of the torque limit

void sortUnique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

ControlledDrive::ControlledDrive(std::unique_ptr<control::Controller> controller,
                                 Disturbances disturbances,
                                 std::optional<SamplingSettings> sampling,
                                 std::vector<double> torque_limits, bool clamp_integrals)
    : controller_(std::move(controller)),
      disturbances_(std::move(disturbances)),
      sampling_(sampling),
      torque_limits_(std::move(torque_limits)),
      clamp_integrals_(clamp_integrals) {
  if (!controller_) throw std::invalid_argument("ControlledDrive: a controller is required");
  if (static_cast<int>(disturbances_.joints.size()) > controller_->jointCount())
    throw std::invalid_argument("ControlledDrive: more disturbance lists than active joints");
  if (static_cast<int>(torque_limits_.size()) > controller_->jointCount())
    throw std::invalid_argument("ControlledDrive: more torque limits than active joints");
  for (double limit : torque_limits_)
    if (!(limit > 0)) throw std::invalid_argument("ControlledDrive: a torque limit must be > 0");
  const auto check = [](const DisturbanceTimeLaw& law) {
    if (!(law.end > law.start))
      throw std::invalid_argument("ControlledDrive: a disturbance must end after it starts");
  };
  for (const auto& joint : disturbances_.joints)
    for (const auto& d : joint) check(d.law);
  for (const auto& w : disturbances_.wrenches) check(w.law);
  for (const auto& r : controller_->references())
    for (const double t : r.breakpoints()) reference_edges_.push_back(t);
  sortUnique(reference_edges_);
  if (sampling_) {
    if (!(sampling_->rate > 0) || !std::isfinite(sampling_->rate))
      throw std::invalid_argument("ControlledDrive: the sampling rate must be positive");
    if (!(sampling_->horizon >= 0) || !std::isfinite(sampling_->horizon))
      throw std::invalid_argument("ControlledDrive: the sampling horizon must be >= 0");
    // Instants k / rate rather than accumulated sums, so that they do not drift; computed as
    // they are needed. The last is the largest k with k / rate < horizon (k = 0 at least).
    const double k_end = std::ceil(sampling_->horizon * sampling_->rate);
    if (!(k_end < 9e15)) throw std::invalid_argument("ControlledDrive: too many samples");
    last_sample_ = std::max(0L, static_cast<long>(k_end));
    while (last_sample_ > 0 && sampleTime(last_sample_) >= sampling_->horizon) --last_sample_;
    while (sampleTime(last_sample_ + 1) < sampling_->horizon) ++last_sample_;
  }
  disturbance_switches_ = disturbances_.switchTimes();
}

Eigen::VectorXd saturated(const Eigen::VectorXd& u, const std::vector<double>& limits) {
  Eigen::VectorXd out = u;
  for (int k = 0; k < out.size() && k < static_cast<int>(limits.size()); ++k)
    out(k) = std::clamp(out(k), -limits[k], limits[k]);
  return out;
}

bool ControlledDrive::saturates() const {
  return std::any_of(torque_limits_.begin(), torque_limits_.end(),
                     [](double l) { return std::isfinite(l); });
}

std::optional<std::string> sampledOutputWarning(double output_interval, double rate) {
  // A whole number of periods per row within rounding is still a row per period only at 1.
  if (!(output_interval * rate > 1 + 1e-9)) return std::nullopt;
  return "the output interval " + formatNumber(output_interval) +
         " s is longer than the control period " + formatNumber(1 / rate) + " s (" +
         formatNumber(rate) +
         " Hz): trace.csv does not hold every zero-order-hold step and can alias them (a torque "
         "that alternates every sample looks constant); the report's figures are drawn from the "
         "full-rate record, which holds both sides of every step";
}

int ControlledDrive::auxiliaryStateSize() const {
  return controller_->integralStateSize();
}

double ControlledDrive::nextBreakpoint(double t) const {
  const auto after = [t](const std::vector<double>& v) {
    const auto it = std::upper_bound(v.begin(), v.end(), t);
    return it == v.end() ? std::numeric_limits<double>::infinity() : *it;
  };
  double next = after(disturbance_switches_);
  if (!sampling_) return std::min(next, after(reference_edges_));
  const long k = sampleIndex(t) + 1;
  if (k <= last_sample_) next = std::min(next, sampleTime(k));
  return next;
}

double ControlledDrive::controlTime(const plant::DriveInput& in) const {
  // Disturbance switches do not move the reference, so only the reference edges matter here.
  const auto next = std::upper_bound(reference_edges_.begin(), reference_edges_.end(), in.epoch);
  if (next != reference_edges_.end() && in.t >= *next)
    return std::nextafter(*next, -std::numeric_limits<double>::infinity());
  return in.t;
}

long ControlledDrive::sampleIndex(double epoch) const {
  if (epoch < 0) return -1;
  if (epoch >= sampleTime(last_sample_)) return last_sample_;
  // floor(epoch * rate), then corrected for the rounding of the product against k / rate.
  long k = static_cast<long>(std::floor(epoch * sampling_->rate));
  while (k > 0 && sampleTime(k) > epoch) --k;
  while (k < last_sample_ && sampleTime(k + 1) <= epoch) ++k;
  return k;
}

void ControlledDrive::evaluateController(const plant::DriveInput& in) const {
  if (!sampling_) {
    input_.t = controlTime(in);
  } else {
    const long k = sampleIndex(in.epoch);
    const bool at_sample = k >= 0 && in.t == in.epoch && sampleTime(k) == in.epoch;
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
      input_.z == in.z && input_.base_attitude.coeffs() == in.base_attitude.coeffs() &&
      input_.base_position == in.base_position)
    return;
  input_.base_attitude = in.base_attitude;
  input_.base_position = in.base_position;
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
  // In place, as last_.tau + disturbance(n, epoch) sums, without a temporary at every stage.
  tau = last_.tau;
  for (int k = 0; k < tau.size() && k < static_cast<int>(torque_limits_.size()); ++k)
    tau(k) = std::clamp(tau(k), -torque_limits_[k], torque_limits_[k]);
  for (int k = 0; k < tau.size(); ++k) {
    double d = 0;  // added even when 0: the sum turns a -0 torque into +0, as before
    if (k < static_cast<int>(disturbances_.joints.size()))
      for (const auto& j : disturbances_.joints[k]) d += j.value * j.law.factor(in.t, in.epoch);
    tau(k) += d;
  }
  dz = last_.dz;  // sampled mode: K_I e held too, i.e. z integrates by forward Euler
  // Integral entry i belongs to joint i mod n (fsmpid-literal keeps two integrals per joint).
  // The hold fades in over the first kClampRamp of the limit past it rather than switching at
  // the limit: a switch there makes the loop slide along |u| = limit, and an error-controlled
  // integrator crawls along a discontinuity.
  const int n = static_cast<int>(last_.tau.size());
  if (clamp_integrals_ && n > 0)
    for (int i = 0; i < dz.size(); ++i) {
      const int k = i % n;
      if (k >= static_cast<int>(torque_limits_.size())) continue;
      const double past = std::abs(last_.tau(k)) / torque_limits_[k] - 1.0;
      if (past > 0) dz(i) *= std::max(0.0, 1.0 - past / kClampRamp);
    }
}

DriveEvaluation ControlledDrive::evaluateAt(const plant::DriveInput& in) const {
  evaluateController(in);
  DriveEvaluation r;
  r.control = last_;
  r.applied = saturated(last_.tau, torque_limits_);
  r.disturbance = disturbance(static_cast<int>(in.q.size()), in.t, in.epoch);
  r.tau = r.applied + r.disturbance;
  disturbances_.appendWrenches(in.t, in.epoch, r.wrenches);
  return r;
}

void ControlledDrive::externalWrenches(const plant::DriveInput& in,
                                       std::vector<plant::ExternalWrench>& out) const {
  disturbances_.appendWrenches(in.t, in.epoch, out);
}

}  // namespace spacearm::sim
