// A sweep (or one shard of it) as a SQLite file: the `meta` table (what was swept, by which
// program) and the `runs` table (one row per controller and run). docs/sweeps.md has the schema.
#pragma once

#include <cstddef>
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

// What a sweep file may hold before it is refused. A sweep has at most kMaxSweepRuns runs of each
// of at most kMaxSweepControllers controllers, so at most 1.6 million rows (each row read is
// checked against the meta's runs and controllers, and a repeated one is refused, so the row
// count cannot pass runs x controllers); such a file is a few hundred MiB.
inline constexpr std::size_t kMaxSweepFileBytes = std::size_t{1} << 30;
inline constexpr std::size_t kMaxSweepControllers = 16;
inline constexpr std::size_t kMaxMetaRows = 256;
inline constexpr std::size_t kMaxSweepText = std::size_t{64} << 10;  // a meta value or a reason
// The SQLite virtual-machine steps one read may take, a backstop for what the checks above miss;
// set far above what a plain table of the largest sweep should need (not measured at that size).
inline constexpr long long kMaxSweepReadSteps = 4'000'000'000LL;

// Reads a file written by writeSweepDatabase; throws SweepError for anything else: not a regular
// file or over kMaxSweepFileBytes, `meta` or `runs` not a plain table (a view, a virtual table),
// a NULL where spacearm writes a value, a value of another type or out of range (named by table,
// row and column), a run or controller outside the meta's, a row repeated. Opened read-only,
// with triggers and views off and the schema untrusted.
SweepData readSweepDatabase(const std::filesystem::path& path);

}  // namespace spacearm::sweep
