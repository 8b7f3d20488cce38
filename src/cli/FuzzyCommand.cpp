// `spacearm fuzzy`: the fuzzy gain map K'_p, K'_d, alpha over a grid of (e, de), as CSV.
#include <cmath>
#include <iostream>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/ScenarioSource.h"
#include "control/FuzzyGainScheduler.h"
#include "sim/Trace.h"

namespace spacearm::cli {

namespace {

struct FuzzyOptions {
  std::string file;
  double step = 0.1;
  double range = 1.2;
  bool no_clamp = false;
};

int printMap(const FuzzyOptions& o) {
  if (!(o.step > 0) || !std::isfinite(o.step) || !(o.range >= 0) || !std::isfinite(o.range))
    throw std::invalid_argument("--step must be positive and --range non-negative");
  // At most 1001 x 1001 rows (~50 MB of CSV): checked before the division can overflow.
  constexpr long kMaxPerAxis = 1001;
  if (2 * o.range / o.step > kMaxPerAxis)
    throw std::invalid_argument("--range " + sim::formatNumber(o.range) + " --step " +
                                sim::formatNumber(o.step) + " gives over " +
                                std::to_string(kMaxPerAxis) +
                                " points per axis; take a larger --step or a smaller --range");
  const long count = std::lround(2 * o.range / o.step);
  if (std::abs(count * o.step - 2 * o.range) > 1e-9 * std::max(1.0, o.range))
    throw std::invalid_argument("--range must be a whole number of --step on each side");
  control::FuzzySchedulerParameters p = resolveScenario(o.file, "").control.fuzzy;
  if (o.no_clamp) p.clamp_to_universe = false;
  const control::FuzzyGainScheduler scheduler(p);
  std::string out = "e,de,kp,kd,alpha\n";
  for (long i = 0; i <= count; ++i) {
    const double e = sim::gridPoint(-o.range, o.step, i);  // e outer, de inner, ascending
    for (long j = 0; j <= count; ++j) {
      const double de = sim::gridPoint(-o.range, o.step, j);
      const control::ScheduledGains g = scheduler.evaluate(e, de);
      for (double x : {e, de, g.KPN, g.KDN}) out += sim::formatNumber(x) + ",";
      out += sim::formatNumber(g.alpha) + "\n";
    }
  }
  std::cout << out;
  return 0;
}

}  // namespace

Action addFuzzyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "fuzzy", "Print the fuzzy gain map over [-range, range]^2 as CSV (e,de,kp,kd,alpha)");
  auto o = std::make_shared<FuzzyOptions>();
  cmd->add_option("scenario", o->file, "Scenario file whose [control.fuzzy] to use");
  cmd->add_option("--step", o->step, "Grid step (default 0.1)");
  cmd->add_option("--range", o->range, "Half-width of the grid (default 1.2)");
  cmd->add_flag("--no-clamp", o->no_clamp, "Evaluate outside the universe without clamping");
  addQuietOption(*cmd);
  return [o] { return printMap(*o); };
}

}  // namespace spacearm::cli
