// What `sweep` and `merge` write into their output folder: sweep.sqlite, and for a whole sweep
// its page and figures; runs.csv with --format csv.
#pragma once

#include <string>
#include <vector>

#include "cli/OutputStaging.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::cli {

// The top-level names the output may have (checked against the user's files before any run).
std::vector<std::string> sweepEntries(bool page, bool csv);

// Writes the database into the staging folder, reads it back and makes the page from what was
// read (so a sweep and a merge of its shards render the same rows); then runs.csv when asked.
void writeSweepOutput(OutputStaging& staging, const sweep::SweepData& data, bool page, bool csv);

// --format: "sqlite" (the default) or "csv" (runs.csv as well).
bool csvFormat(const std::string& format);

}  // namespace spacearm::cli
