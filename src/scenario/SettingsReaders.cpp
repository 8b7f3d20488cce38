// The settings of what is done with a case: the run's length, grid and integrator, what the
// report shows ([report]) and what `spacearm sweep` draws ([sweep]).
#include "scenario/SettingsReaders.h"

#include <algorithm>
#include <cmath>

#include "control/ControllerKind.h"
#include "scenario/ScenarioLimits.h"

namespace spacearm::scenario {

// The run's length and grid, the integrator and its limits.
void readRun(const LocatedTable& top, sim::RunSettings& run) {
  run.duration = top.number("duration", run.duration, positiveUpTo(kMaxTime, "s"));
  run.output_interval =
      top.number("output_interval", run.output_interval, closed(1e-6, kMaxTime, "s"));
  if (run.output_interval > run.duration)
    top.fail("output_interval", "must not exceed the duration");
  if (run.duration / run.output_interval > kMaxRows)
    top.fail("output_interval", "gives " + shortText(run.duration / run.output_interval) +
                                    " output rows: at most 1e6 (duration / output_interval)");
  auto integ = top.table("integrator");
  if (!integ) return;
  integ->allowOnly({"method", "accuracy", "constraint_tolerance", "max_step", "max_steps",
                    "interpolate_output"});
  const std::string method = integ->string("method", sim::toString(run.integrator.method));
  if (!sim::parseIntegratorMethod(method, run.integrator.method))
    integ->fail("method",
                "must be one of " + sim::integratorMethodNames() + " (got \"" + method + "\")");
  // Tighter than 1e-14 is below what double precision can deliver; looser than 1e-2 is no
  // solution at all (and Simbody asserts on accuracies near 1).
  const NumberRange accuracy = {1e-14, 1e-2, true, false};
  run.integrator.accuracy = integ->number("accuracy", run.integrator.accuracy, accuracy);
  run.integrator.constraint_tolerance =
      integ->number("constraint_tolerance", run.integrator.constraint_tolerance, accuracy);
  run.integrator.max_step =
      integ->number("max_step", run.integrator.max_step, closed(0, run.duration, "s"));
  if (run.integrator.max_step > 0 && run.duration / run.integrator.max_step > 1e8)
    integ->fail("max_step", "would take over 1e8 steps (duration / max_step)");
  run.integrator.max_steps = integ->integer("max_steps", run.integrator.max_steps, closed(1, 1e8));
  run.integrator.interpolate_output =
      integ->boolean("interpolate_output", run.integrator.interpolate_output);
}

namespace {

// Whether every listed controller is a closed loop (no open-loop run among them).
bool closedLoopsOnly(const Scenario& sc) {
  return !sc.controllers.empty() &&
         std::none_of(sc.controllers.begin(), sc.controllers.end(),
                      [](control::ControllerKind k) { return control::traitsOf(k).open_loop; });
}

}  // namespace

// Without method and accuracy, the settings are chosen for the runs: CPodes at 1e-10 with
// interpolated rows for continuous closed loops (stiff once they settle: RK-Merson's steps are
// then bound by its stability), DOP853 at 1e-12 for open-loop verification runs (smooth, not
// stiff: an 8th-order method's steps are long), RK-Merson at 1e-10
// under held torques (each sample interval is then the plant alone, not stiff, and the steps are
// bound by the samples). A BDF restarts at every sample of a zero-order hold, so a file's cpodes
// runs sampled control as RK-Merson.
void chooseIntegrator(const LocatedTable& top, Scenario& sc) {
  const auto integ = top.table("integrator");
  sim::IntegratorSettings& is = sc.run.integrator;
  if (integ && (integ->has("method") || integ->has("accuracy"))) {
    sc.integrator_origin = IntegratorOrigin::Given;
    if (!sc.sample_rate || is.method != sim::IntegratorMethod::CPodes) return;
    is.method = sim::IntegratorMethod::RungeKuttaMerson;
    sc.integrator_origin = IntegratorOrigin::SampledInsteadOfBdf;
    const Location& at = integ->node("method")->source();
    sc.warnings.push_back(sc.source + ":" + std::to_string(at.begin.line) + ":" +
                          std::to_string(at.begin.column) + ": " + integ->qualified("method") +
                          ": \"cpodes\" would restart at every control sample (" +
                          shortText(sc.run.duration * *sc.sample_rate) +
                          " of them): the sampled runs use rk-merson at accuracy " +
                          shortText(is.accuracy) + " instead");
    return;
  }
  if (!closedLoopsOnly(sc)) {
    sc.integrator_origin = IntegratorOrigin::OpenLoopDefault;
    is.method = sim::IntegratorMethod::Dop853;
    return;
  }
  if (sc.sample_rate) {
    sc.integrator_origin = IntegratorOrigin::SampledDefault;
    is.accuracy = kClosedLoopAccuracy;
    return;
  }
  sc.integrator_origin = IntegratorOrigin::ClosedLoopDefault;
  is.method = sim::IntegratorMethod::CPodes;
  is.accuracy = kClosedLoopAccuracy;
  if (!(integ && integ->has("interpolate_output"))) is.interpolate_output = true;
}

// [report]: the report's title, which runs get the per-run figures, and the frames' camera.
void readReportSettings(const LocatedTable& t, Scenario& sc) {
  t.allowOnly({"title", "figures_for", "view"});
  if (t.has("title")) {
    const std::string title = t.string("title", "");
    if (title.find_first_not_of(" \t") == std::string::npos) t.fail("title", "must not be empty");
    if (title.size() > 200) t.fail("title", "must be at most 200 bytes long");
    if (std::any_of(title.begin(), title.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
      t.fail("title", "must be one line of text, without control characters");
    sc.report.title = title;
  }
  if (t.has("figures_for")) {
    const auto names = t.strings("figures_for", 0, {});
    auto& only = sc.report.figures_for.emplace();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto kind = control::controllerKindNamed(names[i]);
      if (!kind ||
          std::find(sc.controllers.begin(), sc.controllers.end(), *kind) == sc.controllers.end())
        t.fail(t.node("figures_for")->as_array()->get(i)->source(),
               t.qualified("figures_for") + "[" + std::to_string(i) + "]",
               "\"" + names[i] + "\" is not one of the scenario's `controllers`");
      only.push_back(*kind);
    }
  }
  if (t.isArray("view")) {
    const auto v = t.numbers("view", {2}, {}, closed(-360, 360, "deg"));
    if (!(std::abs(v[1]) <= 90))
      t.fail("view", "elevation (the second number) must be in [-90, 90] deg");
    sc.report.view = "angles";
    sc.report.view_azimuth_deg = v[0];
    sc.report.view_elevation_deg = v[1];
  } else {
    const std::string view = t.string("view", sc.report.view);
    if (view != "auto" && view != "top" && view != "front" && view != "side" && view != "iso")
      t.fail("view",
             "must be \"auto\", \"top\", \"front\", \"side\", \"iso\" or [azimuth, "
             "elevation] in degrees (got \"" +
                 view + "\")");
    sc.report.view = view;
  }
}

// [sweep]: how many plants `spacearm sweep` draws, how far from the controller's model, which
// parameters and from which seed.
SweepSettings readSweepSettings(const LocatedTable& t) {
  t.allowOnly({"runs", "spread", "seed", "parameters", "distribution"});
  SweepSettings s;
  s.runs = t.integer("runs", s.runs, closed(1, static_cast<double>(kMaxSweepRuns)));
  s.spread = t.number("spread", s.spread, closed(0, kMaxSweepSpread));
  // Any TOML integer within +-2^53 reads (asNumber); a seed is one of the non-negative ones.
  const long seed = t.integer("seed", static_cast<long>(s.seed), closed(-1e300, 1e300));
  if (seed < 0)
    t.fail("seed", "must be a whole number from 0 to 2^53 = 9007199254740992 (got " +
                       std::to_string(seed) + ")");
  s.seed = static_cast<std::uint64_t>(seed);
  if (t.has("parameters")) {
    const auto names = t.strings("parameters", 0, {});
    if (names.empty()) t.fail("parameters", "must name at least one of mass, inertia, length");
    std::vector<std::string> chosen;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto& known = sweepParameterNames();
      const Location& at = t.node("parameters")->as_array()->get(i)->source();
      const std::string key = t.qualified("parameters") + "[" + std::to_string(i) + "]";
      if (std::find(known.begin(), known.end(), names[i]) == known.end())
        t.fail(at, key, "unknown parameter \"" + names[i] + "\" (known: mass, inertia, length)");
      if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i)
        t.fail(at, key, "\"" + names[i] + "\" is listed twice");
    }
    // Kept in the one order of sweepParameterNames(): the same set is the same sweep.
    for (const auto& n : sweepParameterNames())
      if (std::find(names.begin(), names.end(), n) != names.end()) chosen.push_back(n);
    s.parameters = chosen;
  }
  s.distribution = t.string("distribution", s.distribution);
  const auto& kinds = sweepDistributionNames();
  if (std::find(kinds.begin(), kinds.end(), s.distribution) == kinds.end())
    t.fail("distribution", "must be \"uniform\" or \"normal\" (got \"" + s.distribution + "\")");
  return s;
}

}  // namespace spacearm::scenario
