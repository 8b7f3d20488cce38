// From a scenario to finished runs.
#include "scenario/ScenarioRun.h"

#include <limits>
#include <memory>

#include "sim/ClosedLoopTrace.h"
#include "sim/ControlledDrive.h"

namespace spacearm::scenario {

std::optional<double> disturbanceOnset(const Scenario& sc) {
  std::optional<double> onset;
  const auto add = [&onset](double start) { onset = std::min(onset.value_or(start), start); };
  for (const auto& joint : sc.disturbances.joints)
    for (const auto& d : joint)
      if (d.value != 0) add(d.law.start);
  for (const auto& w : sc.disturbances.wrenches)
    if (!w.wrench.force.isZero(0) || !w.wrench.torque.isZero(0)) add(w.law.start);
  return onset;
}

std::vector<model::JointLimits> jointLimits(const Scenario& sc) {
  const int n = sc.system.armLinkCount();
  std::vector<model::JointLimits> limits(static_cast<std::size_t>(n));
  bool any = false;
  for (int k = 0; k < n; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    if (kk < sc.system.joint_limits.size()) limits[kk] = sc.system.joint_limits[kk];
    if (kk < sc.torque_limits.size() && sc.torque_limits[kk])
      limits[kk].effort = sc.torque_limits[kk];
    any = any || limits[kk].any();
  }
  if (!any) limits.clear();
  return limits;
}

plant::BaseMotion baseMotionFor(const Scenario& sc) {
  const plant::InitialConditions& ic = sc.initial;
  bool planar = model::movesInAPlane(sc.system) && plant::aboutZ(ic.base_attitude) &&
                plant::aboutZ(ic.base_angular_velocity);
  for (const auto& w : sc.disturbances.wrenches)
    planar =
        planar && w.wrench.force.z() == 0 && w.wrench.torque.x() == 0 && w.wrench.torque.y() == 0;
  return planar ? plant::BaseMotion::Planar : plant::BaseMotion::Spatial;
}

namespace {

// Per joint, the torque the drive clips to (infinity: none); empty when saturation is off.
std::vector<double> clipLimits(const Scenario& sc, const std::vector<model::JointLimits>& limits) {
  std::vector<double> clip;
  if (!sc.saturate) return clip;
  for (const auto& l : limits)
    clip.push_back(l.effort ? *l.effort : std::numeric_limits<double>::infinity());
  return clip;
}

sim::RunResult failedRun(const std::exception& e) {
  sim::RunResult r;
  r.ok = false;
  r.failure = e.what();
  return r;
}

sim::RunResult openLoopRun(const Scenario& sc) {
  auto drive = std::make_shared<sim::OpenLoopDrive>(sc.torques);
  const plant::Plant plant(sc.plant, sc.system, drive, baseMotionFor(sc));
  return sim::simulate(plant, sc.initial, sc.run);
}

// gjm-rmrc's task on the controller's own arm (its estimate, else the plant's parameters); no
// [[task]]: the end effector held where it starts.
control::GjmRmrcSettings taskSettings(const Scenario& sc) {
  control::GjmRmrcSettings s;
  s.arm = sc.estimate ? *sc.estimate : sc.system;
  s.initial_q = sc.initial.q.size() ? sc.initial.q : Eigen::VectorXd::Zero(s.arm.armLinkCount());
  s.initial_base_attitude = sc.initial.base_attitude;
  if (sc.task) {
    s.task = *sc.task;
  } else {
    s.task.target = control::poseAtRest(s.arm, s.initial_q, s.initial_base_attitude).p;
  }
  return s;
}

ControllerRun controllerRun(const Scenario& sc, control::ControllerKind controller) {
  ControllerRun run;
  run.controller = controller;
  if (control::traitsOf(controller).open_loop) {
    run.result = openLoopRun(sc);
    run.verdict = sim::openLoopVerdict(run.result.ok, run.result.failure);
    return run;
  }
  control::ControllerSettings settings = sc.control;
  settings.kind = controller;
  const model::DemParameters estimate = model::mapToDem(sc.estimate ? *sc.estimate : sc.system);
  std::optional<sim::SamplingSettings> sampling;
  if (sc.sample_rate) sampling = sim::SamplingSettings{*sc.sample_rate, sc.run.duration};
  if (controller == control::ControllerKind::GjmRmrc) settings.rmrc = taskSettings(sc);
  const std::vector<model::JointLimits> limits = jointLimits(sc);
  auto drive = std::make_shared<sim::ControlledDrive>(
      control::makeController(settings, estimate, sc.references), sc.disturbances, sampling,
      clipLimits(sc, limits), sc.anti_windup);
  const plant::Plant plant(sc.plant, sc.system, drive, baseMotionFor(sc));
  const sim::ClosedLoopTrace columns(plant, *drive);
  run.result = sim::simulate(plant, sc.initial, sc.run, &columns, /*full_rate=*/true);
  sim::MetricsContext cx;
  cx.references = sc.references;
  cx.disturbance_onset = disturbanceOnset(sc);
  cx.delta = sc.control.sliding_mode.delta;
  cx.limits = limits;
  cx.task_orientation = sc.task && sc.task->orientation_rpy;
  if (sc.task) cx.task_damping_threshold = sc.task->damping_threshold;
  if (!run.result.full_rate.columns().empty() && run.result.full_rate.rowCount() > 1)
    run.metrics = sim::computeRunMetrics(run.result.full_rate, cx);
  run.verdict = sim::judgeRun(run.result.ok, run.result.failure, run.result.full_rate, run.metrics,
                              cx, limits);
  return run;
}

}  // namespace

// What fails while the plant or controller is built, or the metrics computed, is a failed run
// like a diverging one: the other runs go on.
sim::RunResult runScenario(const Scenario& sc) {
  try {
    return openLoopRun(sc);
  } catch (const std::exception& e) {
    return failedRun(e);
  }
}

ControllerRun runController(const Scenario& sc, control::ControllerKind controller) {
  try {
    return controllerRun(sc, controller);
  } catch (const std::exception& e) {
    ControllerRun run;
    run.controller = controller;
    run.result = failedRun(e);
    run.verdict = sim::openLoopVerdict(false, run.result.failure);
    return run;
  }
}

}  // namespace spacearm::scenario
