// A sweep (or one shard of it) as a SQLite file: the `meta` table (what was swept, by which
// program) and the `runs` table (one row per controller and run). docs/sweeps.md has the schema.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sweep/SweepRun.h"

namespace spacearm::sweep {

// Raised when `schema_version` of the meta table changes meaning or a column is renamed.
inline constexpr int kSweepSchemaVersion = 1;

// A database that cannot be read or written, or parts that do not belong together: bad input
// (exit status 2). The message starts with the file it is about.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The meta table's rows, in the order written: key and text value.
using SweepMeta = std::vector<std::pair<std::string, std::string>>;

struct SweepData {
  SweepMeta meta;
  SweepColumns columns;
  std::vector<RunRow> rows;  // in the order of the meta's controllers, then by run
};

// The value of `key` in the meta rows (throws SweepError naming `where` when it is missing).
const std::string& metaValue(const SweepMeta& meta, const std::string& key,
                             const std::string& where);

// The rows ordered as SweepData keeps them: by the meta's `controllers`, then by run index.
void sortRows(SweepData& data);

// Writes a new file at `path` (which must not exist) in one transaction.
void writeSweepDatabase(const std::filesystem::path& path, const SweepData& data);

// Reads a file written by writeSweepDatabase; throws SweepError for anything else.
SweepData readSweepDatabase(const std::filesystem::path& path);

}  // namespace spacearm::sweep
