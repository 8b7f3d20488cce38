// Writes a command's output so that nothing but spacearm's own files is ever replaced, and a
// reader sees the previous output or the new one, never a mix.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace spacearm::cli {

// A target folder that cannot take the output (bad input: exit status 2).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The marker a written output holds at its top level: which entries spacearm wrote there.
inline constexpr const char* kOutputMarker = ".spacearm-output";

// The output of one command into one target folder.
//
// The constructor checks the target before any work is done: system folders (/, /usr, the home
// folder, ...) and regular files are refused; a folder is taken when it does not exist, is
// empty, or holds a previous output of spacearm (its marker); a folder holding anything else
// only with `force`, and even then no entry spacearm did not write is replaced (a planned entry
// that collides with one is refused). Stale staging folders of killed runs are removed.
//
// Files are written into a fresh staging folder. commit() then makes them visible:
// - whole: when the target holds nothing but spacearm's entries and plain files of the user's
//   (carried over as hard links: the same files), the staging folder and the target are
//   exchanged in one rename (renameat2 RENAME_EXCHANGE), then the old one is removed;
// - entry by entry: when the target holds folders of the user's, is the working folder (or
//   holds it), or is a mount point; each of spacearm's entries is exchanged in one rename, the
//   pages last, and the user's entries are left alone.
// A staging that is never committed is removed by the destructor (or, after a kill, by the next
// run into the same target).
class OutputStaging {
 public:
  // `entries`: the top-level names the output will have (checked against the user's files).
  OutputStaging(std::filesystem::path target, std::vector<std::string> entries, bool force);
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
  void commitWhole();
  void commitEntries();

  std::filesystem::path target_;  // absolute
  std::filesystem::path staging_;
  std::vector<std::string> previous_entries_;  // what the target's marker lists
  std::vector<std::string> user_files_;        // the user's plain files at the target's top
  bool whole_ = true;
  bool committed_ = false;
};

// The absolute form of a folder given on the command line; throws OutputError for system folders.
std::filesystem::path checkedOutputPath(const std::filesystem::path& target);

}  // namespace spacearm::cli
