// One controller's evaluation timed at a fixed pose: what the closed loop pays per stage, and a
// zero-order hold per sample.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "control/ControllerFactory.h"
#include "model/DemParameters.h"
#include "scenario/Scenario.h"

namespace spacearm::bench {

// Times `kind` of the scenario's controller settings, on its DEM, at (t, q, dq) and zero
// integral state; q(0) moves by 1e-9 each time, so no evaluation can be folded into the last.
inline void timeControllerEvaluation(benchmark::State& state, const scenario::Scenario& sc,
                                     control::ControllerKind kind, double t,
                                     const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  control::ControllerSettings settings = sc.control;
  settings.kind = kind;
  auto controller = control::makeController(settings, model::mapToDem(sc.system), sc.references);
  control::ControlInput in;
  in.t = t;
  in.q = q;
  in.dq = dq;
  in.z = Eigen::VectorXd::Zero(controller->integralStateSize());
  control::ControlOutput out;
  for (auto _ : state) {
    controller->evaluate(in, out);
    benchmark::DoNotOptimize(out.tau(0));
    in.q(0) += 1e-9;
  }
}

}  // namespace spacearm::bench
