// The closed-loop trace columns: reference, error, sliding surface, Lyapunov functions, gains.
#pragma once

#include <string>
#include <vector>

#include "plant/Plant.h"
#include "sim/ControlledDrive.h"
#include "sim/Simulation.h"

namespace spacearm::sim {

// The columns ClosedLoopTrace adds after traceColumns(n), for n active joints (numbered from 2):
// qd, e, de, S per joint; V, dV, VM, dVM; Kp, Kd, Ki per joint; u per joint (the controller's
// torque, as the actuators give it); dist per joint (the disturbance; the plant's tau = u + dist);
// with torque limits, uc per joint last (the torque the law commands, before it is clipped to u).
std::vector<std::string> closedLoopColumns(int active_joints, bool saturated = false);

// Every column of a closed-loop run's trace, in order: traceColumns(n), then closedLoopColumns(n).
std::vector<std::string> closedLoopTraceColumns(int active_joints, bool saturated = false);

// The columns of the external wrenches on each body that has one, after those above: F_ee_x,
// F_ee_y, F_ee_z, T_ee_x, T_ee_y, T_ee_z (the end effector's force, N, and torque, N m, in G),
// then F_base_* and T_base_* likewise.
std::vector<std::string> wrenchColumns(const Disturbances& d);

// The columns of a law that follows an end-effector task, last: ee_d_x, ee_d_y, ee_d_z (the
// desired end-effector position, m, in G), ee_m_x, ee_m_y, ee_m_z (where the controller's model
// puts it from the measured base pose and q; the plant's own is ee_x, ee_y, ee_z), ee_rot_err
// (the model's orientation error, rad; 0 for a position task), w_base_x, w_base_y, w_base_z (the
// base's angular velocity, rad/s, in G), gjm_sigma_min (the smallest singular value of the
// Jacobian the law inverts: J*'s task rows, or J* P in the reaction null space).
std::vector<std::string> taskColumns();

// qd, e, de, S per joint; V = 1/2 S^T S and V_M = 1/2 s^T M* s (s = K_D^-1 S) with their rates;
// K_P, K_D, K_I per joint; the controller's torque u and the disturbance torque. The rates use
// the plant's accelerations and the scheduled gains' rates: dS = K_D dde + K_P de + K_I e +
// dK_D/dt de + dK_P/dt e, the time derivative of S along the run. Then wrenchColumns, the sum of
// the external wrenches on each body.
class ClosedLoopTrace : public TraceExtension {
 public:
  ClosedLoopTrace(const plant::Plant& plant, const ControlledDrive& drive)
      : plant_(plant), drive_(drive) {}
  std::vector<std::string> columns() const override;
  void append(const SimTK::State& s, std::vector<double>& row) const override;

 private:
  const plant::Plant& plant_;
  const ControlledDrive& drive_;
};

}  // namespace spacearm::sim
