// What `spacearm compare` found, as data: what moved beyond its tolerance, what is on one side
// only, and how much was compared.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/Tolerances.h"
#include "graphics/raster/Image.h"

namespace spacearm::compare {

// A metric of metrics.json ("joints.2.iae" of run "paper-step/fsmpid") that moved.
struct MetricChange {
  std::string run, metric;
  nlohmann::json baseline, changed;  // numbers, strings, bools or null
  Tolerance tolerance;               // for numbers
};

// A trace column whose largest difference over the common rows is beyond its tolerance.
struct ColumnChange {
  std::string run, column;
  double max_abs_difference = 0;
  double at_t = 0;   // where it is largest
  double scale = 0;  // max |baseline| over the common rows, what rtol multiplies
  Tolerance tolerance;
};

// Trace rows whose t is on one side only (the grids differ: another interval or a shorter run).
struct GridChange {
  std::string run;
  std::size_t baseline_rows = 0, changed_rows = 0, common_rows = 0;
};

// A verdict of the claims audit that changed (empty: the claim is absent on that side).
struct ClaimChange {
  std::string claim;
  std::string baseline_verdict, changed_verdict;
  std::string baseline_evidence, changed_evidence;
};

// A PNG that moved: its pixels beyond the tolerance, or its size.
struct ImageChange {
  std::string path;  // relative to the report
  int baseline_width = 0, baseline_height = 0, changed_width = 0, changed_height = 0;
  int max_channel_difference = 0;    // over all pixels (sizes equal)
  std::size_t differing_pixels = 0;  // beyond the tolerance's max_channel
  double differing_share = 0;
  graphics::raster::Image difference;     // amplified; empty when the sizes differ
  std::string baseline_png, changed_png;  // the files' bytes, for the page (moved images only)
  bool resized() const {
    return baseline_width != changed_width || baseline_height != changed_height;
  }
};

// Something present on one side only: a case, a run, a metric, a trace column, a claim, an image.
struct OneSided {
  std::string what;          // "case", "run", "file", "metric", "trace column", "claim", "image"
  std::string name;          // "paper-step", "paper-step/fsmpid", "paper-step/fsmpid: joints.3.iae"
  bool in_baseline = false;  // else in the new side only
};

struct Comparison {
  std::string baseline, changed;  // the folders as given
  std::string kind;               // "report" or "run output"
  ToleranceSettings tolerances;

  std::vector<MetricChange> metrics;
  std::vector<ColumnChange> columns;
  std::vector<GridChange> grids;
  std::vector<ClaimChange> claims;
  std::vector<ImageChange> images;
  std::vector<OneSided> one_sided;

  // How much was compared on both sides.
  std::size_t runs_compared = 0, metrics_compared = 0, columns_compared = 0, claims_compared = 0,
              images_compared = 0;

  bool moved() const {
    return !metrics.empty() || !columns.empty() || !grids.empty() || !claims.empty() ||
           !images.empty() || !one_sided.empty();
  }
};

}  // namespace spacearm::compare
