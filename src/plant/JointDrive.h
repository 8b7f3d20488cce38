// What drives the active joints of a plant: torques (and any integrated state) from t, q, dq.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "plant/ExternalWrench.h"

namespace spacearm::plant {

// Evaluated at every integrator stage. Piecewise-defined inputs (steps, pulses) must not switch
// inside a step: the simulation stops at each breakpoint and passes the last one passed as
// `epoch`; such inputs take the value they have at `epoch` (sinusoids use t itself).
struct DriveInput {
  double t = 0;
  double epoch = 0;
  Eigen::VectorXd q, dq;  // active joint angles and rates, as measured
  Eigen::VectorXd z;      // the drive's own integrated state (size auxiliaryStateSize())
  // The base's attitude and the position of its centre of mass in G (the DEM: its pivot body's).
  Eigen::Quaterniond base_attitude = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
};

class JointDrive {
 public:
  virtual ~JointDrive() = default;

  // Size of z, integrated by the simulation together with the plant (e.g. a PID's integral).
  virtual int auxiliaryStateSize() const { return 0; }

  // The first time after t where the drive's inputs jump (+infinity when none follows). Asked
  // one at a time, so that a drive with a breakpoint every millisecond holds none of them.
  virtual double nextBreakpoint(double /*t*/) const {
    return std::numeric_limits<double>::infinity();
  }

  // Every breakpoint in (0, horizon), in increasing order.
  std::vector<double> breakpointsBefore(double horizon) const {
    std::vector<double> out;
    for (double b = nextBreakpoint(0); b < horizon; b = nextBreakpoint(b)) out.push_back(b);
    return out;
  }

  // tau: torque on each active joint; dz: dz/dt (size auxiliaryStateSize()).
  virtual void evaluate(const DriveInput& in, Eigen::VectorXd& tau, Eigen::VectorXd& dz) const = 0;

  // Whether the drive also applies external wrenches (fixed for its life: a plant that cannot
  // take them refuses the drive at construction).
  virtual bool appliesExternalWrenches() const { return false; }
  // The external wrenches at this input, appended to `out` (which the caller clears).
  virtual void externalWrenches(const DriveInput& /*in*/,
                                std::vector<ExternalWrench>& /*out*/) const {}
};

}  // namespace spacearm::plant
