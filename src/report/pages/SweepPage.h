// The page of a sweep: per controller, the distributions of the key metrics as box plots (with
// the outliers) and ECDFs, the worst runs with the command that reruns each, the failed runs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Fonts.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::report {

// A distribution the page shows: one number per run, from the row's metric columns.
struct SweepMetric {
  std::string key;     // the catalogue key ("iae", ...)
  std::string name;    // "IAE", ...
  std::string unit;    // "rad s", ...
  std::string how;     // how a run's number comes from its columns, for the caption
  bool sum_of_joints;  // per-joint metrics: summed (IAE) or their largest (the others)
};

// IAE (summed over the joints), overshoot and peak torque (largest joint), chattering, recovery
// time and the largest base rotation.
const std::vector<SweepMetric>& sweepPageMetrics();

// A run's number for `m`: none when the run failed or the metric does not apply to it.
std::optional<double> sweepMetricValue(const sweep::SweepData& data, const sweep::RunRow& row,
                                       const SweepMetric& m);

// Every finite value of `m` over the runs of `controller`, in row order.
std::vector<double> sweepValues(const sweep::SweepData& data, const std::string& controller,
                                const SweepMetric& m);

// The figure of one metric: a box plot per controller over an ECDF per controller.
graphics::plot::Figure sweepMetricFigure(const sweep::SweepData& data, const SweepMetric& m);

// The command that reruns run k of `controller` alone (`spacearm sweep ... --only-run K`).
std::string rerunCommand(const sweep::SweepData& data, const std::string& controller, long k);

// Writes every figure (`<key>.png`, `<key>.svg`, `<key>.pdf`) through `write` (a path relative to
// the page's folder and the bytes) and returns index.html. Made from the rows and the meta table
// alone (never the wall times), so a merged sweep gives the same bytes as an unsharded one.
// The file of the sweep's runs the page links: `spacearm sweep`'s sweep.sqlite beside it, or
// the report's runs.csv (a table of the same rows, no database).
struct SweepDataLink {
  std::string href = "sweep.sqlite";  // relative to the page
  bool database = true;               // the sweep's database (its `runs` and `meta` tables)
};

std::string writeSweepPage(
    const sweep::SweepData& data, const graphics::plot::Fonts& fonts,
    const std::function<void(const std::filesystem::path&, const std::string&)>& write,
    const SweepDataLink& link = {});

}  // namespace spacearm::report
