// The audit's view of the runs: each case's kind from its scenario, each run's metrics and end S.
#include "report/audit/AuditedRuns.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "model/JointNumbering.h"

namespace spacearm::report {

std::vector<study::AuditedRun> auditedRuns(const std::vector<ReportCase>& cases) {
  std::vector<study::AuditedRun> out;
  for (const ReportCase& rc : cases) {
    const scenario::Scenario& sc = rc.scenario;
    study::AuditedRun base;
    base.case_name = sc.name;
    base.paper_system = model::sameSystem(sc.system, model::table4());
    base.exact_model = !sc.estimate.has_value();
    if (sc.estimate)
      for (std::size_t i = 0; i < sc.system.bodies.size(); ++i) {
        const auto &plant = sc.system.bodies[i], &model = sc.estimate->bodies[i];
        base.model_error =
            std::max({base.model_error, std::abs(model.mass / plant.mass - 1),
                      (model.inertia - plant.inertia).norm() / plant.inertia.norm()});
      }
    base.step_references = std::all_of(sc.references.begin(), sc.references.end(), [](auto& r) {
      return std::holds_alternative<control::StepReference>(r.shape());
    });
    for (const auto& joint : sc.disturbances.joints) {
      double d = 0;
      // What still acts at the end: the steps not switched off before it (a sinusoid's mean is 0).
      for (const auto& step : joint)
        if (step.law.kind == sim::DisturbanceTimeLaw::Kind::Step &&
            !(step.law.end <= sc.run.duration))
          d += step.value;
      base.disturbance.push_back(d);
    }
    base.k1 = sc.control.sliding_mode.k1;
    base.k2 = sc.control.sliding_mode.k2;
    base.delta = sc.control.sliding_mode.delta;
    for (const scenario::ControllerRun& run : rc.runs) {
      if (!run.result.ok || !run.metrics) continue;
      study::AuditedRun r = base;
      r.controller = run.controller;
      r.metrics = *run.metrics;
      const sim::Trace& t = run.result.trace;
      for (std::size_t j = 0; j < r.metrics.joints.size(); ++j) {
        const std::string S = "S" + model::jointLabel(j);
        if (t.indexOf(S) >= 0 && t.rowCount() > 0) r.final_S.push_back(t.column(S).back());
      }
      if (run.controller == control::ControllerKind::GjmRmrc && sc.task) {
        r.task_mode = sc.task->mode;
        for (std::size_t j = 0; j < r.metrics.joints.size(); ++j) {
          const std::string q = "q" + model::jointLabel(j);
          if (t.indexOf(q) < 0 || t.rowCount() == 0) continue;
          // The audit may see the last row alone (the report keeps no more once a case is
          // written): the travel is from the scenario's initial angle.
          const double q0 = j < static_cast<std::size_t>(sc.initial.q.size())
                                ? sc.initial.q(static_cast<Eigen::Index>(j))
                                : 0.0;
          const double travel = std::abs(t.column(q).back() - q0);
          if (travel > r.joint_travel_max) {
            r.joint_travel_max = travel;
            r.joint_travel_joint = j;
          }
        }
      }
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace spacearm::report
