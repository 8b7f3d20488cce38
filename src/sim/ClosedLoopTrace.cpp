// Evaluation of the closed-loop columns at a recorded state.
#include "sim/ClosedLoopTrace.h"

#include "control/Lyapunov.h"
#include "model/JointNumbering.h"

namespace spacearm::sim {

std::vector<std::string> closedLoopColumns(int n, bool saturated) {
  std::vector<std::string> c;
  for (const char* prefix : {"qd", "e", "de", "S"})
    for (int k = 0; k < n; ++k) c.push_back(prefix + model::jointLabel(k));
  for (const char* name : {"V", "dV", "VM", "dVM"}) c.push_back(name);
  for (int k = 0; k < n; ++k)
    for (const char* prefix : {"Kp", "Kd", "Ki"}) c.push_back(prefix + model::jointLabel(k));
  for (const char* prefix : {"u", "dist"})
    for (int k = 0; k < n; ++k) c.push_back(prefix + model::jointLabel(k));
  if (saturated)
    for (int k = 0; k < n; ++k) c.push_back("uc" + model::jointLabel(k));
  return c;
}

std::vector<std::string> closedLoopTraceColumns(int n, bool saturated) {
  std::vector<std::string> c = traceColumns(n);
  const std::vector<std::string> closed = closedLoopColumns(n, saturated);
  c.insert(c.end(), closed.begin(), closed.end());
  return c;
}

namespace {

bool hasWrenchOn(const Disturbances& d, plant::WrenchBody body) {
  for (const auto& w : d.wrenches)
    if (w.wrench.body == body) return true;
  return false;
}

constexpr plant::WrenchBody kWrenchBodies[] = {plant::WrenchBody::EndEffector,
                                               plant::WrenchBody::Base};

}  // namespace

std::vector<std::string> wrenchColumns(const Disturbances& d) {
  std::vector<std::string> c;
  for (const plant::WrenchBody body : kWrenchBodies) {
    if (!hasWrenchOn(d, body)) continue;
    const std::string at = body == plant::WrenchBody::Base ? "_base" : "_ee";
    for (const char* v : {"F", "T"})
      for (const char* axis : {"_x", "_y", "_z"}) c.push_back(v + at + axis);
  }
  return c;
}

std::vector<std::string> taskColumns() {
  std::vector<std::string> c;
  for (const char* v : {"ee_d", "ee_m"})
    for (const char* axis : {"_x", "_y", "_z"}) c.push_back(std::string(v) + axis);
  c.push_back("ee_rot_err");
  for (const char* axis : {"_x", "_y", "_z"}) c.push_back(std::string("w_base") + axis);
  c.push_back("gjm_sigma_min");
  return c;
}

std::vector<std::string> ClosedLoopTrace::columns() const {
  std::vector<std::string> c = closedLoopColumns(plant_.activeJointCount(), drive_.saturates());
  for (const std::string& w : wrenchColumns(drive_.disturbances())) c.push_back(w);
  if (drive_.controller().followsTask())
    for (const std::string& t : taskColumns()) c.push_back(t);
  return c;
}

void ClosedLoopTrace::append(const SimTK::State& s, std::vector<double>& row) const {
  const int n = plant_.activeJointCount();
  const DriveEvaluation ev = drive_.evaluateAt(plant_.driveInput(s));
  const control::ControlOutput& o = ev.control;
  const SimTK::Vector& udot = s.getUDot();
  Eigen::VectorXd ddq(n);
  for (int k = 0; k < n; ++k) ddq(k) = udot[udot.size() - n + k];
  const control::SurfaceRates r = control::surfaceRates(o, ddq);

  for (const Eigen::VectorXd* v : {&o.qd, &o.e, &o.de, &o.S})
    row.insert(row.end(), v->data(), v->data() + n);
  row.push_back(control::slidingLyapunov(o.S));
  row.push_back(control::slidingLyapunovRate(o.S, r.dS));
  row.push_back(control::inertiaLyapunov(o.S, o.KD, o.Mstar));
  row.push_back(control::inertiaLyapunovRate(o.S, r.dS, o.KD, r.dKD, o.Mstar, o.dMstar));
  for (int k = 0; k < n; ++k)
    for (double g : {o.KP(k), o.KD(k), o.KI(k)}) row.push_back(g);
  row.insert(row.end(), ev.applied.data(), ev.applied.data() + n);
  row.insert(row.end(), ev.disturbance.data(), ev.disturbance.data() + n);
  if (drive_.saturates()) row.insert(row.end(), o.tau.data(), o.tau.data() + n);
  for (const plant::WrenchBody body : kWrenchBodies) {
    if (!hasWrenchOn(drive_.disturbances(), body)) continue;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (const plant::ExternalWrench& w : ev.wrenches)
      if (w.body == body) {
        force += w.force;
        torque += w.torque;
      }
    row.insert(row.end(), force.data(), force.data() + 3);
    row.insert(row.end(), torque.data(), torque.data() + 3);
  }
  if (!drive_.controller().followsTask()) return;
  for (const Eigen::VectorXd* v : {&o.ee_desired, &o.ee_model})
    row.insert(row.end(), v->data(), v->data() + 3);
  row.push_back(o.ee_orientation_error);
  const Eigen::Vector3d w = plant_.baseAngularVelocity(s);
  row.insert(row.end(), w.data(), w.data() + 3);
  row.push_back(o.task_sigma_min);
}

}  // namespace spacearm::sim
