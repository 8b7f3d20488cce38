// Cost of the closed loop (fsmpid on the free-floating plant) beside the open-loop plant, per
// simulated second and per integrator step, and of one controller evaluation.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "ControllerEvaluation.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/ScenarioRun.h"
#include "sim/ControlledDrive.h"
#include "sim/Simulation.h"

namespace {

using namespace spacearm;

void report(benchmark::State& state, long steps, double seconds) {
  const double it = static_cast<double>(state.iterations());
  state.counters["steps/sim_s"] = benchmark::Counter(static_cast<double>(steps) / it / seconds);
  state.counters["us/step"] = benchmark::Counter(
      static_cast<double>(steps) / it,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The open-loop benchmark's settings (accuracy 1e-12, 0.01 s output, 10 s) on RK-Merson, which
// the closed-loop benchmarks use too, so that the comparison is at the same accuracy and the same
// integrator (the open-loop runs' own default is DOP853, PlantBench).
sim::RunSettings openLoopSettings() {
  sim::RunSettings run = scenario::embeddedScenario("open-loop-sinusoid-free-floating").run;
  run.duration = 10;
  run.integrator.method = sim::IntegratorMethod::RungeKuttaMerson;
  return run;
}

// The plant and controller alone: no trace columns, no full-rate record.
void closedLoopDynamics(benchmark::State& state) {
  const scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  const model::DemParameters estimate = model::mapToDem(sc.system);
  sim::RunSettings run = openLoopSettings();
  long steps = 0;
  for (auto _ : state) {
    control::ControllerSettings settings = sc.control;
    settings.kind = control::ControllerKind::Fsmpid;
    auto drive = std::make_shared<sim::ControlledDrive>(
        control::makeController(settings, estimate, sc.references), sc.disturbances);
    const plant::Plant plant(sc.plant, sc.system, drive);
    steps += sim::simulate(plant, sc.initial, run).steps;
  }
  report(state, steps, run.duration);
}
BENCHMARK(closedLoopDynamics)->Unit(benchmark::kMillisecond);

// What `spacearm run` does per controller: the above plus the closed-loop columns at the output
// instants and at every step (for the metrics), and the metrics.
void closedLoopRun(benchmark::State& state) {
  scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  sc.run = openLoopSettings();
  long steps = 0;
  for (auto _ : state)
    steps += scenario::runController(sc, control::ControllerKind::Fsmpid).result.steps;
  report(state, steps, sc.run.duration);
}
BENCHMARK(closedLoopRun)->Unit(benchmark::kMillisecond);

// The same with the case's own settings, as the report runs it (CPodes at 1e-10, 40 s, 0.02 s
// rows interpolated between steps).
void closedLoopRunAsFiled(benchmark::State& state) {
  const scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  long steps = 0;
  for (auto _ : state)
    steps += scenario::runController(sc, control::ControllerKind::Fsmpid).result.steps;
  report(state, steps, sc.run.duration);
}
BENCHMARK(closedLoopRunAsFiled)->Unit(benchmark::kMillisecond);

// The plant alone on the closed loop's own motion: the torques fsmpid applied (recorded at every
// integrator step), replayed open loop by cubic Hermite interpolation, so that the integrator
// meets the same trajectory, at the same accuracy.
class ReplayDrive : public plant::JointDrive {
 public:
  explicit ReplayDrive(const sim::Trace& full_rate) : t_(full_rate.column("t")) {
    for (const char* c : {"tau2", "tau3"}) tau_.push_back(full_rate.column(c));
  }
  void evaluate(const plant::DriveInput& in, Eigen::VectorXd& tau,
                Eigen::VectorXd& dz) const override {
    const auto it = std::upper_bound(t_.begin(), t_.end(), in.t);
    const std::size_t i =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(it - t_.begin(), 1) - 1, t_.size() - 2);
    const double h = t_[i + 1] - t_[i], s = (in.t - t_[i]) / h;
    tau.resize(2);
    for (int k = 0; k < 2; ++k) {
      const auto& y = tau_[k];
      auto slope = [&](std::size_t j) {
        const std::size_t a = j == 0 ? 0 : j - 1, b = std::min(j + 1, t_.size() - 1);
        return (y[b] - y[a]) / (t_[b] - t_[a]);
      };
      const double m0 = slope(i) * h, m1 = slope(i + 1) * h;
      tau(k) = (2 * s * s * s - 3 * s * s + 1) * y[i] + (s * s * s - 2 * s * s + s) * m0 +
               (-2 * s * s * s + 3 * s * s) * y[i + 1] + (s * s * s - s * s) * m1;
    }
    dz.resize(0);
  }

 private:
  std::vector<double> t_;
  std::vector<std::vector<double>> tau_;
};

void openLoopReplay(benchmark::State& state) {
  scenario::Scenario sc = scenario::embeddedScenario("paper-step");
  sc.run = openLoopSettings();
  const sim::Trace full =
      scenario::runController(sc, control::ControllerKind::Fsmpid).result.full_rate;
  auto drive = std::make_shared<ReplayDrive>(full);
  long steps = 0;
  for (auto _ : state) {
    const plant::Plant plant(sc.plant, sc.system, drive);
    steps += sim::simulate(plant, sc.initial, sc.run).steps;
  }
  report(state, steps, sc.run.duration);
}
BENCHMARK(openLoopReplay)->Unit(benchmark::kMillisecond);

// The open-loop plant at the same accuracy (sinusoidal torques, same output interval).
void openLoopPlant(benchmark::State& state) {
  scenario::Scenario sc = scenario::embeddedScenario("open-loop-sinusoid-free-floating");
  sc.run = openLoopSettings();
  long steps = 0;
  for (auto _ : state) steps += scenario::runScenario(sc).steps;
  report(state, steps, sc.run.duration);
}
BENCHMARK(openLoopPlant)->Unit(benchmark::kMillisecond);

void controllerEvaluation(benchmark::State& state) {
  bench::timeControllerEvaluation(state, scenario::embeddedScenario("paper-step"),
                                  control::ControllerKind::Fsmpid, 1.0, Eigen::Vector2d(0.3, 0.1),
                                  Eigen::Vector2d(0.2, -0.1));
}
BENCHMARK(controllerEvaluation);

}  // namespace
