// The closed-loop drive: a controller on the active joints, plus the disturbances.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/Controller.h"
#include "plant/JointDrive.h"
#include "sim/Disturbance.h"

namespace spacearm::sim {

// Zero-order hold of the whole controller: it sees t, q, dq, z only at the sample instants
// k / rate (k = 0, 1, ... while k / rate < horizon; always k = 0), and its tau and dz stay constant
// in between.
struct SamplingSettings {
  double rate = 1000.0;  // Hz
  double horizon = 0.0;  // s: the last sample is before this (the run's duration)
};

// Why a trace at `output_interval` does not show a sampled controller as it acts, when its rows
// are further apart than the control period 1 / rate (they can alias the held steps: a torque
// that alternates every sample looks constant at every second one); nullopt otherwise.
std::optional<std::string> sampledOutputWarning(double output_interval, double rate);

// What the drive applies at one input: the controller's output (diagnostics included; its tau is
// the commanded torque), the controller torque the actuators give (the commanded one clipped to
// the torque limits), the disturbance torque, and the torque on the plant, applied + disturbance;
// the external wrenches on the bodies.
struct DriveEvaluation {
  control::ControlOutput control;
  Eigen::VectorXd applied;
  Eigen::VectorXd disturbance;
  Eigen::VectorXd tau;
  std::vector<plant::ExternalWrench> wrenches;
};

// The commanded torque u clipped to [-limit_k, limit_k] per joint (limits shorter than u, or an
// infinite limit: that joint is not clipped).
Eigen::VectorXd saturated(const Eigen::VectorXd& u, const std::vector<double>& limits);

// Drives the plant's active joints with a controller. The joint disturbances are added to the
// plant torque and the external wrenches applied to the bodies; the controller never sees them. z
// is the controller's integral state.
//
// Torque limits (actuator saturation): the plant gets the controller's torque clipped to
// +-torque_limits[k] on joint k; the controller's own output and its integral state are left as
// the law computes them (no anti-windup: the paper's laws have none). In sampled mode the held
// output is clipped, so the applied torque is held too. The disturbance is not clipped: it is
// not the actuators'.
//
// Continuous mode: the controller is evaluated at every integrator stage. Its reference must
// not jump inside a step, and the simulation stops exactly at each breakpoint, but the last stage
// of the step that ends at a breakpoint is evaluated at t == breakpoint while the epoch is still
// the previous one; a right-continuous reference has already jumped there. So once t reaches the
// first breakpoint after the epoch, the controller is evaluated at the left limit just below it.
//
// Sampled mode: the drive cannot see the state at the last sample from a later stage, so it
// caches it. The simulation stops at each sample instant and advances the epoch there; the next
// stage it evaluates is at t == epoch exactly, on the state at the sample. At such an input the
// controller is evaluated and its output held; every other input reuses the held output until
// the next sample (a step ending at a sample uses the old one: the left limit). Reference edges
// are not breakpoints in this mode, as the controller only sees the reference at the samples.
// The cache makes one drive serve one run at a time (a run's start, t == epoch == 0, resets it).
class ControlledDrive : public plant::JointDrive {
 public:
  // disturbances.joints[k]: those on active joint k (may be shorter than the joint count).
  // Throws std::invalid_argument for a null controller, more disturbance lists than joints, a
  // disturbance that ends before it starts, a non-positive rate or a negative horizon, more
  // torque limits than joints or a limit that is not positive (infinity: none). With
  // `clamp_integrals`, a joint's integral state stops (dz_k = 0) while its commanded torque is
  // past its limit (anti-windup by clamping; every integral of that joint, for every law).
  ControlledDrive(std::unique_ptr<control::Controller> controller, Disturbances disturbances = {},
                  std::optional<SamplingSettings> sampling = std::nullopt,
                  std::vector<double> torque_limits = {}, bool clamp_integrals = false);

  int auxiliaryStateSize() const override;
  // Continuous: every reference edge and disturbance start and end. Sampled: every sample
  // instant and disturbance start and end.
  double nextBreakpoint(double t) const override;
  void evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                Eigen::VectorXd& dz) const override;
  bool appliesExternalWrenches() const override { return !disturbances_.wrenches.empty(); }
  void externalWrenches(const plant::DriveInput& in,
                        std::vector<plant::ExternalWrench>& out) const override;

  // The full evaluation at one input, as evaluate() would do it (and with the same effect on the
  // sampled-mode hold). Sampled mode throws std::logic_error for an input after a sample that
  // was never evaluated at its instant.
  DriveEvaluation evaluateAt(const plant::DriveInput& in) const;

  // The controller output of the latest evaluation (empty before the first one).
  const control::ControlOutput& lastOutput() const { return last_; }
  const control::Controller& controller() const { return *controller_; }
  bool sampled() const { return sampling_.has_value(); }
  // Whether some joint's torque is clipped (a finite limit).
  bool saturates() const;
  const std::vector<double>& torqueLimits() const { return torque_limits_; }

  // The disturbance torque on each of n joints at (t, epoch) (steps on when start <= epoch < end).
  Eigen::VectorXd disturbance(int n, double t, double epoch) const {
    return disturbances_.jointTorques(n, t, epoch);
  }
  const Disturbances& disturbances() const { return disturbances_; }

 private:
  // The time the continuous-mode controller is evaluated at (see the class comment).
  double controlTime(const plant::DriveInput& in) const;
  // Index of the last sample instant <= epoch (-1 before the first), and the instant of index k.
  long sampleIndex(double epoch) const;
  double sampleTime(long k) const { return static_cast<double>(k) / sampling_->rate; }
  void evaluateController(const plant::DriveInput& in) const;

  mutable std::unique_ptr<control::Controller> controller_;  // evaluate() is const
  Disturbances disturbances_;
  std::optional<SamplingSettings> sampling_;
  std::vector<double> torque_limits_;
  bool clamp_integrals_ = false;
  std::vector<double> reference_edges_;       // Reference::breakpoints(): sorted, unique
  std::vector<double> disturbance_switches_;  // starts and ends, sorted, unique
  long last_sample_ = -1;                     // sampled mode: the index of the last sample instant

  mutable control::ControlInput input_;  // scratch
  mutable control::ControlOutput last_;
  mutable long held_sample_ = -1;   // sampled mode: the sample last_ belongs to (-1: none)
  mutable bool evaluated_ = false;  // last_ is the controller's output at input_
  mutable double evaluated_t_ = 0;
};

}  // namespace spacearm::sim
