// The run cache: each run's result kept in a folder under a hash of everything that determines
// it, read back only when every check passes (docs/run-cache.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/cache/DrawnFiles.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"
#include "study/RobustnessStudy.h"
#include "sweep/SweepRun.h"

namespace spacearm::report {

// The default bound on the cache folder's entries: 512 MiB.
inline constexpr std::uint64_t kDefaultCacheBytes = std::uint64_t{512} << 20;

// The first line of every entry: the kind of file and its format's version.
inline constexpr const char* kRunCacheHeader = "spacearm run cache 1";

// What a run's result depends on beyond its scenario: the program (version, build type, the
// build's identity: its sources, non-page resources, compiled-in headers, compiler and flags;
// and the SHA-256 of the loaded shared libraries' build-ids), so that any build that can run or
// draw otherwise misses, while one whose templates, style sheet or page scripts alone changed
// reads the entries.
std::string programIdentity();

// What made a run, as text: the program, what kind of run (`what`: the controller's name, or the
// open-loop verification run), the resolved scenario (every setting, the integrator's included),
// the wall-time limit, and the URDF files' texts. Its SHA-256 is the run's key.
std::string runKeyText(const scenario::Scenario& sc, std::string_view what,
                       std::string_view program);

// A run's entry: the header lines (the kind, the key, the payload's length and SHA-256) and the
// payload (encodeRun's bytes).
std::string runEntry(const std::string& key, const scenario::ControllerRun& run);
// The run in an entry read back, when the entry is whole, of this key, and its payload intact.
std::optional<scenario::ControllerRun> runFromEntry(std::string_view entry, const std::string& key);

class RunCache {
 public:
  // A cache in `dir` (made when missing) of at most `max_bytes` of entries after trim().
  RunCache(std::filesystem::path dir, std::uint64_t max_bytes, std::string program);

  // The key of a run: runKeyText's SHA-256, 64 hex digits.
  std::string keyOf(const scenario::Scenario& sc, std::string_view what) const;

  // The run kept under `key`, when its entry passes every check (then its time is touched, the
  // newest); none otherwise: the entry is missing, unreadable, foreign or damaged.
  std::optional<scenario::ControllerRun> load(const std::string& key);
  // Keeps a run under `key` (written atomically). A run that failed is not kept (its failure may
  // be the wall-time limit's), nor one larger than the bound. A cache that cannot be written is
  // only said once: the report does not depend on it.
  void store(const std::string& key, const scenario::ControllerRun& run);

  // The same for a sweep's row (kept only when the run did not fail).
  std::optional<sweep::RunRow> loadRow(const std::string& key);
  void storeRow(const std::string& key, const sweep::RunRow& row);

  // The same for a case's tuning: fills `t`'s kept fields (RunRecord.h's encodeTuning); false
  // when there is no good entry. Kept only when it did not fail. Counted as runs.
  bool loadTuning(const std::string& key, study::CaseTuning& t);
  void storeTuning(const std::string& key, const study::CaseTuning& t);

  // The key of a drawn part: the program, the part and its options (`part`, e.g. "case frames
  // with animation"), and the keys of every run it is drawn from, in order.
  std::string partKey(std::string_view part, const std::vector<std::string>& run_keys) const;
  // The files of a drawn part kept under `key` (an entry of its own kind, ".drawn", checked as a
  // run's), counted apart from the runs.
  std::optional<std::vector<DrawnFile>> loadFiles(const std::string& key);
  void storeFiles(const std::string& key, const std::vector<DrawnFile>& files);

  // Drops the oldest entries (by modification time) until the rest fit in the bound.
  void trim();

  const std::filesystem::path& dir() const { return dir_; }
  int hits() const { return hits_; }
  int misses() const { return misses_; }
  int partHits() const { return part_hits_; }
  int partMisses() const { return part_misses_; }
  // Why the cache could not be written, the first time it could not ("": it could).
  std::string writeProblem() const;

 private:
  // An entry's file: a run's (or a sweep row's) ".run", a drawn part's ".drawn".
  std::filesystem::path entryPath(const std::string& key, bool drawn = false) const;
  // The entry's file read whole (bounded by the cache's bound), or none.
  std::optional<std::string> read(const std::string& key, bool drawn = false) const;
  void write(const std::string& key, std::string_view payload, bool drawn = false);
  template <class T>
  std::optional<T> counted(std::optional<T> value, const std::string& key, bool drawn = false);

  std::filesystem::path dir_;
  std::uint64_t max_bytes_;
  std::string program_;
  std::atomic<int> hits_{0}, misses_{0}, part_hits_{0}, part_misses_{0};
  mutable std::mutex problem_mutex_;
  std::string write_problem_;
};

// The cache folder when none is given: $XDG_CACHE_HOME/spacearm when that is an absolute path,
// else $HOME/.cache/spacearm; none without either.
std::optional<std::filesystem::path> defaultCacheDir();

}  // namespace spacearm::report
