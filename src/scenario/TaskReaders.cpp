// [[task]]: the end-effector target, its path and time law, and the checks against the arm.
#include "scenario/TaskReaders.h"

#include <algorithm>
#include <cmath>

#include "control/GjmRmrcController.h"
#include "model/GeneralizedJacobian.h"
#include "scenario/ScenarioLimits.h"

namespace spacearm::scenario {

namespace {

constexpr NumberRange kCoordinate = closed(-kMaxLength, kMaxLength, "m");

double linkLength(const model::ManipulatorParameters& p, std::size_t i) {
  return (p.bodies[i].L + p.bodies[i].R).norm();
}

std::string located(const Scenario& sc, const LocatedTable& t, const std::string& key) {
  const toml::node* n = t.node(key);
  const Location& at = n ? n->source() : t.where();
  return sc.source + ":" + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column) +
         ": " + t.qualified(key) + ": ";
}

void readPath(const LocatedTable& t, control::EndEffectorTask& task) {
  const std::string path = t.string("path", "linear");
  if (path == "linear") {
    for (const char* key : {"center", "axis", "angle"})
      if (t.has(key)) t.fail(key, "only a circular path has it (path = \"circular\")");
    if (!t.has("target"))
      t.fail(t.where(), t.qualified("target"), "needs `target = [x, y, z]` (m, in G)");
    task.target = t.vec3("target", Eigen::Vector3d::Zero(), kCoordinate);
    return;
  }
  if (path != "circular")
    t.fail("path", "must be \"linear\" or \"circular\" (got \"" + path + "\")");
  task.path = control::TaskPath::Circular;
  if (t.has("target"))
    t.fail("target", "a circular path ends where its angle takes it: give center, axis, angle");
  for (const char* key : {"center", "axis", "angle"})
    if (!t.has(key))
      t.fail(t.where(), t.qualified(key), "a circular path needs center, axis and angle");
  task.center = t.vec3("center", Eigen::Vector3d::Zero(), kCoordinate);
  const Eigen::Vector3d axis = t.vec3("axis", Eigen::Vector3d::UnitZ(), closed(-1e3, 1e3));
  if (!(axis.norm() > 1e-9)) t.fail("axis", "must not be zero");
  task.axis = axis.normalized();
  task.angle = t.number("angle", 0, closed(-100, 100, "rad"));
}

void readLaw(const LocatedTable& t, control::EndEffectorTask& task, int n) {
  task.start = t.number("start", 0, kTime);
  if (!t.has("duration"))
    t.fail(t.where(), t.qualified("duration"), "needs `duration` (s): how long the motion takes");
  task.duration = t.number("duration", 1, positiveUpTo(kMaxTime, "s"));
  if (t.has("orientation"))
    task.orientation_rpy = t.vec3("orientation", Eigen::Vector3d::Zero(), closed(-10, 10, "rad"));
  const std::string mode = t.string("mode", "rmrc");
  if (mode == "rns") {
    task.mode = control::TaskMode::Rns;
    if (n < task.dimension() + 3)
      t.fail("mode",
             "rns keeps the joint rates where the base does not turn (3 conditions), so "
             "a " +
                 std::to_string(task.dimension()) + "-D task needs at least " +
                 std::to_string(task.dimension() + 3) + " joints; the arm has " +
                 std::to_string(n) + " (use mode = \"rmrc\")");
  } else if (mode != "rmrc") {
    t.fail("mode", "must be \"rmrc\" or \"rns\" (got \"" + mode + "\")");
  }
  task.gain = t.number("gain", task.gain, closed(0, kMaxGain, "1/s"));
  task.damping = t.number("damping", task.damping, closed(0, kMaxGain));
}

// The target, or every point of the arc, within the arm's reach of its shoulder at the start.
void checkReach(const LocatedTable& t, const Scenario& sc, const control::EndEffectorTask& task) {
  model::GeneralizedJacobian g(sc.system);
  const Eigen::VectorXd q0 =
      sc.initial.q.size() ? sc.initial.q : Eigen::VectorXd::Zero(sc.system.armLinkCount());
  const Eigen::Matrix3d R0 = sc.initial.base_attitude.normalized().toRotationMatrix();
  computeGeneralizedJacobian(sc.system, R0, Eigen::Vector3d::Zero(), q0, g);
  computeGeneralizedJacobian(sc.system, R0, -g.p_GC, q0, g);
  const Eigen::Vector3d shoulder = g.p_Ji[1];
  const double reach = armReach(sc.system);
  const int samples = task.path == control::TaskPath::Linear ? 1 : 64;
  for (int k = 1; k <= samples; ++k) {
    const double t_k = task.start + task.duration * k / samples;
    const Eigen::Vector3d x = control::sampleTask(task, g.p_E, g.R_Gi.back(), t_k).x;
    const double d = (x - shoulder).norm();
    if (d > reach)
      t.fail(task.path == control::TaskPath::Linear ? "target" : "angle",
             "the point (" + shortText(x.x()) + ", " + shortText(x.y()) + ", " + shortText(x.z()) +
                 ") m is " + shortText(d) +
                 " m from the shoulder (joint 2 at the initial pose), beyond the arm's reach of " +
                 shortText(reach) + " m (the sum of its link lengths)");
  }
}

void checkSpeed(const LocatedTable& t, Scenario& sc, const control::EndEffectorTask& task) {
  const auto bound = jointSpeedBound(sc.system);
  if (!bound) return;
  const Eigen::VectorXd q0 =
      sc.initial.q.size() ? sc.initial.q : Eigen::VectorXd::Zero(sc.system.armLinkCount());
  const Eigen::Vector3d p0 = control::poseAtRest(sc.system, q0, sc.initial.base_attitude).p;
  const double peak = control::peakTaskSpeed(task, p0);
  if (peak > *bound)
    sc.warnings.push_back(located(sc, t, "duration") + "the path's peak speed " + shortText(peak) +
                          " m/s is above the " + shortText(*bound) +
                          " m/s the joints' velocity limits allow at most: the end effector "
                          "will lag (a longer duration lowers the speed)");
}

}  // namespace

double armReach(const model::ManipulatorParameters& p) {
  double reach = 0;
  for (std::size_t i = 1; i < p.bodies.size(); ++i) reach += linkLength(p, i);
  return reach;
}

std::optional<double> jointSpeedBound(const model::ManipulatorParameters& p) {
  const int n = p.armLinkCount();
  if (static_cast<int>(p.joint_limits.size()) < n || n == 0) return std::nullopt;
  double bound = 0, beyond = armReach(p);
  for (int k = 0; k < n; ++k) {
    const auto& v = p.joint_limits[static_cast<std::size_t>(k)].velocity;
    if (!v) return std::nullopt;
    bound += *v * beyond;
    beyond -= linkLength(p, static_cast<std::size_t>(k) + 1);
  }
  return bound;
}

std::optional<control::EndEffectorTask> readTask(const LocatedTable& top, Scenario& sc) {
  if (!top.has("task")) return std::nullopt;
  const std::vector<LocatedTable> tasks = top.tables("task");
  if (tasks.empty()) return std::nullopt;
  const LocatedTable& t = tasks.front();
  if (tasks.size() > 1)
    tasks[1].fail(tasks[1].where(), tasks[1].path(), "only one [[task]] is read");
  t.allowOnly({"start", "duration", "path", "target", "center", "axis", "angle", "orientation",
               "mode", "gain", "damping"});
  const int n = sc.system.armLinkCount();
  if (n < 1) t.fail(t.where(), t.path(), "the arm has no joints: there is nothing to move");
  if (std::find(sc.controllers.begin(), sc.controllers.end(), control::ControllerKind::GjmRmrc) ==
      sc.controllers.end())
    t.fail(t.where(), t.path(),
           "only gjm-rmrc follows a task, and `controllers` does not list it (controllers = "
           "[\"gjm-rmrc\"])");
  control::EndEffectorTask task;
  readPath(t, task);
  readLaw(t, task, n);
  checkReach(t, sc, task);
  checkSpeed(t, sc, task);
  return task;
}

}  // namespace spacearm::scenario
