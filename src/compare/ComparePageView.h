// The compare page as data: what it shows, in the order it shows it, all of it text; built from
// a Comparison, rendered by templates/compare.html.mustache.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "compare/Comparison.h"

namespace spacearm::compare {

// How a difference stands, shown as a badge on its row.
enum class DifferenceStatus {
  beyond_tolerance,  // numbers further apart than atol + rtol * scale
  changed,           // a string, a bool or the kind of a value; a time grid
  resized,           // an image of another size
};

// A moved metric or trace column: where ("paper-step/fsmpid", "joints.2.iae") and its numbers,
// one per column of the table after the name.
struct DifferenceRow {
  std::string run, name;
  std::vector<std::string> values;
  DifferenceStatus status = DifferenceStatus::beyond_tolerance;
};

// A table of differences under a section heading; the page leaves out a section with no rows.
struct DifferenceTable {
  std::string id, title;             // the section's anchor and heading
  std::vector<std::string> headers;  // of `values`
  std::vector<DifferenceRow> rows;
};

// A table of plain text cells (the template partial "table").
struct TextTable {
  std::string title;
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
};

// A claim's verdict on one side; an empty verdict: the claim is not on that side.
struct SideVerdict {
  std::string verdict, evidence;
};

struct ClaimRow {
  std::string claim;
  SideVerdict baseline, changed;
};

// One of a moved image's pictures: its file under the output folder and its caption.
struct PagePicture {
  std::string src, caption;
};

struct MovedImage {
  std::string path;  // in the report
  DifferenceStatus status = DifferenceStatus::beyond_tolerance;
  std::string summary;                // how many pixels moved, or the two sizes
  std::vector<PagePicture> pictures;  // baseline, new and (same size) the difference
};

struct ComparePageView {
  std::string baseline, changed, kind;  // the folders as given; "report" or "run output"
  bool moved = false;
  std::string compared;    // "2 runs, 52 metrics, ... compared"
  std::string tolerances;  // the tolerances applied, as a sentence
  DifferenceTable metrics, columns;
  TextTable grids;      // the runs whose time grids differ (with the columns)
  TextTable one_sided;  // what is on one side only
  std::vector<ClaimRow> claims;
  std::vector<MovedImage> images;

  // Every difference the page lists, one-sided entries included.
  std::size_t differences() const {
    return metrics.rows.size() + columns.rows.size() + grids.rows.size() + claims.size() +
           images.size() + one_sided.rows.size();
  }
};

// What the page of `c` shows.
ComparePageView comparePageView(const Comparison& c);

// The page: templates/compare.html.mustache filled from `view`, the style sheet inlined.
std::string comparePage(const ComparePageView& view);

}  // namespace spacearm::compare
