// Writes a command's output so that nothing but spacearm's own files is ever replaced, and a
// reader sees the previous output or the new one, never a mix (docs/safety.md).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/OutputManifest.h"

namespace spacearm::cli {

// A target folder that cannot take the output (bad input: exit status 2).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The manifest a written output holds at its top level: every item spacearm wrote there.
inline constexpr const char* kOutputMarker = ".spacearm-output";

// The output of one command into one target folder.
//
// The constructor checks the target before any work is done:
// - system folders (/, /usr, the home folder, ...), regular files and folders without any write
//   permission are refused, and so is a target that is (or whose replaced entries hold) one of
//   the command's `inputs`;
// - the target is locked (flock on the folder) for the whole run: a second writer waits;
// - a commit that a kill interrupted (its journal) is finished first;
// - an entry is spacearm's only when the marker's manifest lists it and it is, file by file,
//   what was written (type, size, SHA-256); everything else is the user's and is never replaced
//   or removed, with or without `force`: a planned entry that collides with one is refused,
//   naming it. A folder holding entries of the user's and no marker is taken only with `force`.
// - staging folders of killed runs are removed when their stamp proves them spacearm's.
//
// Files are written into a fresh staging folder. commit() then makes them visible:
// - whole: when the target holds nothing but spacearm's entries and plain files of the user's
//   (carried over as hard links: the same files), the staging folder and the target are
//   exchanged in one rename (renameat2 RENAME_EXCHANGE), then the old one is removed;
// - entry by entry: when the target holds folders of the user's, is the working folder (or
//   holds it), or is a mount point. A journal is written first; each of spacearm's entries is
//   then exchanged in one rename, the pages last, and the new manifest renamed into place last
//   of all. A run after a kill finishes what the journal says (roll forward).
// A staging that is never committed is removed by the destructor (or, after a kill, by the next
// run into the same target).
class OutputStaging {
 public:
  // `entries`: the top-level names the output will have (checked against the user's files).
  OutputStaging(std::filesystem::path target, std::vector<std::string> entries, bool force,
                const std::vector<std::filesystem::path>& inputs = {});
  ~OutputStaging();
  OutputStaging(const OutputStaging&) = delete;
  OutputStaging& operator=(const OutputStaging&) = delete;

  // Writes `relative` (e.g. "case/trace.csv") into the staging folder.
  void write(const std::filesystem::path& relative, const std::string& bytes);
  void commit();
  // The staging folder itself, for writers that lay out a tree of their own.
  const std::filesystem::path& dir() const { return staging_; }
  // True when commit() exchanges the whole folder in one step.
  bool whole() const { return whole_; }

 private:
  void lockTarget(const std::string& shown);
  void classifyEntries(const std::string& shown, const std::vector<std::string>& entries,
                       bool force, const std::vector<std::filesystem::path>& inputs);
  void commitWhole();
  void commitEntries();

  std::filesystem::path target_;  // absolute
  std::filesystem::path staging_;
  OutputManifest previous_;              // the target's marker
  HashMemo memo_;                        // the previous output's files, hashed once a run
  std::vector<std::string> ours_;        // the target's entries that are as spacearm wrote them
  std::vector<std::string> user_files_;  // the user's plain files at the target's top
  int lock_fd_ = -1;                     // the target folder, flock'ed
  int staging_lock_fd_ = -1;             // the staging folder, which becomes the target
  bool created_target_ = false;
  bool whole_ = true;
  bool committed_ = false;
};

// The absolute form of a folder given on the command line; throws OutputError for system folders.
std::filesystem::path checkedOutputPath(const std::filesystem::path& target);

}  // namespace spacearm::cli
