// Staged, all-or-nothing output that leaves the user's files alone: a lock, a manifest that
// proves what is spacearm's, stamped staging folders, and a journal for entry-by-entry commits.
#include "cli/OutputStaging.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

#include "base/CheckedWrite.h"
#include "base/InputFile.h"
#include "base/JoinedText.h"
#include "base/QuotedText.h"
#include "cli/StagingStamp.h"

namespace spacearm::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagingInfix = ".spacearm-staging-";
// Inside the target, while an entry-by-entry commit is under way: which staging it installs.
constexpr const char* kJournal = ".spacearm-journal";
// The journal while it is written, renamed to kJournal once whole.
constexpr const char* kJournalTemporary = ".spacearm-journal.tmp";
// The first line of a journal.
constexpr const char* kJournalHeader = "spacearm journal 1";
// Far above any manifest or journal spacearm writes (a report's is some 100 KiB).
constexpr std::size_t kMarkerCap = std::size_t{16} << 20;

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// "NAME" and "NAME, NAME and 3 more": for messages.
std::string someOf(const std::vector<std::string>& names) {
  const std::vector<std::string> first(names.begin(),
                                       names.begin() + std::min<std::size_t>(names.size(), 3));
  std::string out = base::joined(
      first, ", ", [](const std::string& n) { return "'" + base::terminalSafe(n) + "'"; });
  if (names.size() > 3) out += " and " + std::to_string(names.size() - 3) + " more";
  return out;
}

void warn(const std::string& text) {
  std::cerr << "spacearm: warning: " << text << "\n";
}

struct stat lstatOr(const fs::path& p, bool& exists) {
  struct stat st {};
  exists = ::lstat(p.c_str(), &st) == 0;
  return st;
}

bool existsNoFollow(const fs::path& p) {
  bool exists = false;
  lstatOr(p, exists);
  return exists;
}

bool isFolderNoFollow(const fs::path& p) {
  bool exists = false;
  const struct stat st = lstatOr(p, exists);
  return exists && S_ISDIR(st.st_mode);
}

// A manifest file of ours, or nullopt when there is none; throws OutputError when the file is
// there and is not one (a folder, a pipe, too large, or not a well-formed manifest).
std::optional<OutputManifest> readMarker(const fs::path& file) {
  if (!existsNoFollow(file)) return std::nullopt;
  bool exists = false;
  const struct stat st = lstatOr(file, exists);
  if (!S_ISREG(st.st_mode))
    throw OutputError(file.string() +
                      ": is not a regular file (spacearm's marker is one); refusing the folder, "
                      "and leaving it as it is");
  std::string text;
  try {
    text = base::readInputFile(file, kMarkerCap);
  } catch (const base::InputFileError& e) {
    throw OutputError(std::string(e.what()) + "; refusing the folder, and leaving it as it is");
  }
  return parseManifest(text, file);
}

// Removes a folder tree; a failure is reported (never silently left behind).
void removeTree(const fs::path& p, const std::string& what) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) warn("could not remove " + what + " " + p.string() + ": " + ec.message());
}

// One rename that swaps two existing paths (false when the file system cannot do it).
bool exchange(const fs::path& a, const fs::path& b) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
  if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) return false;
  throw std::runtime_error("cannot move " + a.string() + " into place: " + std::strerror(errno));
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw std::runtime_error("cannot move " + from.string() + " to " + to.string() + ": " +
                             ec.message());
}

bool insideOf(const fs::path& inner, const fs::path& outer) {
  const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

// The previous output a whole-folder commit (or a killed one) left at `old`: what its manifest
// proves spacearm's goes, the user's files that are the same files in `target` (hard links)
// go, anything else of the user's goes back into `target` where its name is free, and what
// still cannot be placed is kept and reported.
void removeOldOutput(const fs::path& old, const fs::path& target, HashMemo* memo = nullptr) {
  std::optional<OutputManifest> m;
  try {
    m = readMarker(old / kOutputMarker);
  } catch (const OutputError& e) {
    warn(std::string(e.what()) + " (the earlier output kept at " + old.string() + ")");
    return;
  }
  std::vector<std::string> kept;
  std::error_code ec;
  std::vector<fs::path> names;
  for (fs::directory_iterator it(old, ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path());
  for (const fs::path& p : names) {
    const std::string n = p.filename().string();
    const fs::path now = target / n;
    std::error_code e2;
    if (n == kOutputMarker) {
      continue;
    } else if (n == kStamp) {
      fs::remove(p, e2);
    } else if (m && m->lists(n) && entryIsAsWritten(old, n, *m, nullptr, memo)) {
      fs::remove_all(p, e2);
    } else if (existsNoFollow(now) && fs::equivalent(p, now, e2) && !isFolderNoFollow(p)) {
      fs::remove(p, e2);
    } else if (!existsNoFollow(now)) {
      fs::rename(p, now, e2);
    } else {
      kept.push_back(n);
      continue;
    }
    if (e2) kept.push_back(n + " (" + e2.message() + ")");
  }
  // The manifest goes last: a run killed before this leaves a folder that is still provably
  // an earlier output, and the next run finishes the removal.
  ::unlink((old / kOutputMarker).c_str());
  if (!kept.empty()) {
    warn("kept the earlier output's " + someOf(kept) + " at " + old.string() +
         ": not provably spacearm's, and its name is taken in " + target.string());
    return;
  }
  if (::rmdir(old.c_str()) != 0)
    warn("could not remove the earlier output's folder " + old.string() + ": " +
         std::strerror(errno));
}

// Staging folders named `prefix<pid>` in `dir` whose process is gone: removed when stamped as
// ours or left unfinished by a kill, cleaned as an earlier output when they hold a manifest, else
// left (they are the user's).
void removeStale(const fs::path& dir, const std::string& prefix, const fs::path& target) {
  std::error_code ec;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    found.push_back(it->path());
  for (const fs::path& p : found) {
    const long pid = stagingPid(p.filename().string(), prefix);
    if (pid <= 0 || !isFolderNoFollow(p)) continue;
    if (provenStaleStaging(p, pid) || (!ownerAlive(pid) && unfinishedStaging(p)))
      removeTree(p, "the stale staging folder");
    else if (!ownerAlive(pid) && existsNoFollow(p / kOutputMarker))
      removeOldOutput(p, target);
  }
}

struct Journal {
  std::string staging;                // a name in the target
  std::vector<std::string> removals;  // the previous output's entries the new one has not
};

std::string journalText(const Journal& j) {
  std::string out = std::string(kJournalHeader) + "\nstaging " + j.staging + "\n";
  for (const auto& r : j.removals) out += "remove " + r + "\n";
  return out;
}

Journal parseJournal(const std::string& text, const fs::path& file) {
  std::istringstream in(text);
  std::string line;
  Journal j;
  int n = 0;
  const auto bad = [&](const std::string& why) {
    throw OutputError(file.string() + ":" + std::to_string(n) + ": " + why +
                      "; not a journal spacearm wrote, so the folder is refused");
  };
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != kJournalHeader)
        bad("the first line is not \"" + std::string(kJournalHeader) + "\"");
      continue;
    }
    const std::size_t space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == "staging" && j.staging.empty() && stagingPid(value, kStagingInfix) > 0)
      j.staging = value;
    else if (key == "remove" && plainNameProblem(value).empty())
      j.removals.push_back(value);
    else
      bad("'" + base::terminalSafe(line) + "' is not a line of a journal");
  }
  if (j.staging.empty()) bad("no staging line");
  return j;
}

// The pages last, so that a reader who sees the new index finds every page it links.
void pagesLast(std::vector<std::string>& names) {
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    auto rank = [](const std::string& n) { return n == "index.html" ? 2 : n == "summary.json"; };
    return std::make_pair(rank(a), a) < std::make_pair(rank(b), b);
  });
}

// Installs, entry by entry, what the journal's staging folder holds; safe to run again from any
// point (each step is checked against the manifests first), which is how a kill is recovered.
void rollForward(const fs::path& target, const Journal& j) {
  const fs::path staging = target / j.staging;
  const std::optional<OutputManifest> old_marker = readMarker(target / kOutputMarker);
  std::optional<OutputManifest> fresh;
  if (isFolderNoFollow(staging)) fresh = readMarker(staging / kOutputMarker);
  if (fresh) {
    const fs::path displaced = staging / ".displaced";
    std::error_code ec;
    fs::create_directories(displaced, ec);
    std::vector<std::string> tops = fresh->topEntries();
    pagesLast(tops);
    for (const std::string& n : tops) {
      const fs::path from = staging / n, to = target / n;
      if (existsNoFollow(to) && entryIsAsWritten(target, n, *fresh)) continue;  // done before
      if (!existsNoFollow(from))
        throw OutputError("cannot finish the interrupted output into " + target.string() + ": '" +
                          n + "' is in neither the new output nor the staging folder");
      if (!existsNoFollow(to)) {
        renameOrThrow(from, to);
        continue;
      }
      if (!old_marker || !old_marker->lists(n) || !entryIsAsWritten(target, n, *old_marker))
        throw OutputError("cannot finish the interrupted output into " + target.string() + ": '" +
                          n + "' there is not spacearm's; move it away and run again");
      if (!exchange(from, to)) {
        renameOrThrow(to, displaced / n);
        renameOrThrow(from, to);
      }
    }
    for (const std::string& n : j.removals) {
      const fs::path p = target / n;
      if (existsNoFollow(p) && !fresh->lists(n) && old_marker && old_marker->lists(n) &&
          entryIsAsWritten(target, n, *old_marker))
        renameOrThrow(p, displaced / n);
    }
    renameOrThrow(staging / kOutputMarker, target / kOutputMarker);
    base::syncFolder(target);
  }
  if (::unlink((target / kJournal).c_str()) != 0 && errno != ENOENT)
    throw std::runtime_error("cannot remove " + (target / kJournal).string() + ": " +
                             std::strerror(errno));
  if (existsNoFollow(staging)) removeTree(staging, "the earlier output, kept at");
}

// The names in `target`, sorted.
std::vector<std::string> sortedEntries(const fs::path& target, const std::string& shown) {
  std::error_code ec;
  std::vector<std::string> names;
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path().filename().string());
  if (ec)
    throw OutputError("--out " + shown + ": cannot list " + target.string() + ": " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

// What a kill left of a commit's own bookkeeping, removed when it is that: a stamp in the new
// output (whole-folder commit), a journal's temporary (entry by entry).
bool removedBookkeeping(const fs::path& target, const std::string& n) {
  if (n != kStamp && n != kJournalTemporary) return false;
  std::string text;
  try {
    text = base::readInputFile(target / n, 4096);
  } catch (const std::exception&) {
    return false;
  }
  if (!headedBy(text, n == kStamp ? kStampHeader : kJournalHeader)) return false;
  ::unlink((target / n).c_str());
  return true;
}

// Refuses an output whose entry would replace one of the user's (`changed`: those that were
// spacearm's, and why they are no longer), with or without --force.
void refuseReplacingTheUsers(const std::string& shown, const std::vector<std::string>& entries,
                             const std::vector<std::string>& users,
                             const std::vector<std::pair<std::string, std::string>>& changed) {
  for (const auto& e : entries) {
    if (!contains(users, e)) continue;
    std::string detail = "was not written by spacearm";
    for (const auto& [n, why] : changed)
      if (n == e) detail = "is no longer what spacearm wrote (" + why + ")";
    throw OutputError("--out " + shown + ": '" + base::terminalSafe(e) + "' there " + detail +
                      ", and the output has an entry of that name; refusing to replace it, with " +
                      "or without --force (move it away, choose another --out, or rename the " +
                      "case)");
  }
}

// Refuses an output that would replace one of spacearm's entries holding an input of the
// command's.
void refuseReplacingInputs(const std::string& shown, const fs::path& target,
                           const std::vector<std::string>& ours,
                           const std::vector<fs::path>& inputs) {
  std::error_code ec;
  for (const fs::path& in : inputs) {
    if (in.empty()) continue;
    const fs::path abs = fs::weakly_canonical(fs::absolute(in), ec);
    if (ec || !insideOf(abs, target) || abs == target) continue;
    const std::string top = abs.lexically_relative(target).begin()->string();
    if (contains(ours, top))
      throw OutputError("--out " + shown + ": holds " + base::terminalSafe(in.string()) +
                        ", one of this command's inputs, in spacearm's '" + top +
                        "', which this run would replace; choose another --out");
  }
}

// Whether `target` can be exchanged whole: it is no mount point, and does not hold the working
// folder of this process (nor that of the shell that started it).
bool exchangeableFolder(const fs::path& target) {
  struct stat st_target {
  }, st_parent{};
  const bool mount = ::stat(target.c_str(), &st_target) == 0 &&
                     ::stat(target.parent_path().c_str(), &st_parent) == 0 &&
                     st_target.st_dev != st_parent.st_dev;
  std::error_code ec;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  return !mount && !insideOf(cwd, target);
}

}  // namespace

fs::path checkedOutputPath(const fs::path& target) {
  if (target.empty()) throw OutputError("--out: the output folder must not be empty");
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(target), ec);
  if (ec) abs = fs::absolute(target).lexically_normal();
  if (!abs.has_filename()) abs = abs.parent_path();  // "dir/" is "dir"
  const std::string p = abs.string();
  // Folders of the system, and the home folder: never a report's own folder.
  static const char* kSystem[] = {"/",    "/bin",   "/boot",  "/dev",    "/etc",   "/home",
                                  "/lib", "/lib32", "/lib64", "/libx32", "/media", "/mnt",
                                  "/opt", "/proc",  "/root",  "/run",    "/sbin",  "/srv",
                                  "/sys", "/tmp",   "/usr",   "/var"};
  bool system = abs == abs.root_path();
  for (const char* s : kSystem) system = system || p == s;
  for (const char* s : {"/proc", "/sys", "/dev", "/usr", "/etc", "/boot"})
    system = system || insideOf(abs, s);
  if (const char* home = std::getenv("HOME"); home && *home)
    system = system || abs == fs::weakly_canonical(home, ec);
  if (system)
    throw OutputError("--out " + target.string() + ": refusing to write into " + p +
                      ", a system or home folder; choose a folder of its own (e.g. --out reports)");
  return abs;
}

void OutputStaging::lockTarget(const std::string& shown) {
  bool told = false;
  while (true) {
    const int fd = ::open(target_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
      throw OutputError("--out " + shown + ": cannot open " + target_.string() + ": " +
                        std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      if (!told)
        std::cerr << "spacearm: waiting for another spacearm writing into " << shown << "\n";
      told = true;
      if (::flock(fd, LOCK_EX) != 0) {
        const int e = errno;
        ::close(fd);
        throw OutputError("--out " + shown + ": cannot lock " + target_.string() + ": " +
                          std::strerror(e));
      }
    }
    // The folder we locked must still be the one at the path: a whole-folder commit of the
    // writer we waited for put another in its place.
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) == 0 && ::stat(target_.c_str(), &now) == 0 &&
        held.st_dev == now.st_dev && held.st_ino == now.st_ino) {
      lock_fd_ = fd;
      return;
    }
    ::close(fd);
    if (!existsNoFollow(target_) && ::mkdir(target_.c_str(), 0777) == 0) created_target_ = true;
  }
}

OutputStaging::OutputStaging(fs::path target, std::vector<std::string> entries, bool force,
                             const std::vector<fs::path>& inputs)
    : target_(checkedOutputPath(target)) {
  const std::string shown = base::terminalSafe(target.string());
  const fs::path parent = target_.parent_path();
  const std::string name = target_.filename().string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw OutputError("--out " + shown + ": cannot create " + parent.string() + ": " +
                      ec.message());
  const fs::file_status status = fs::status(target_, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw OutputError("--out " + shown + ": exists and is not a folder");
  for (const fs::path& in : inputs) {
    if (in.empty()) continue;
    const fs::path abs = fs::weakly_canonical(fs::absolute(in), ec);
    if (!ec && abs == target_)
      throw OutputError("--out " + shown + ": is one of this command's inputs (" +
                        base::terminalSafe(in.string()) +
                        "); writing there would replace what is being read; choose another --out");
  }
  if (!fs::exists(status)) {
    if (::mkdir(target_.c_str(), 0777) == 0)
      created_target_ = true;
    else if (errno != EEXIST)
      throw OutputError("--out " + shown + ": cannot create " + target_.string() + ": " +
                        std::strerror(errno));
  }
  try {
    lockTarget(shown);
    struct stat st {};
    if (::stat(target_.c_str(), &st) == 0 && (st.st_mode & 0222) == 0)
      throw OutputError("--out " + shown + ": the folder is read-only (no write permission for " +
                        "anyone); spacearm leaves it as it is (chmod u+w it to let spacearm " +
                        "replace its own files there)");
    const fs::path journal = target_ / kJournal;
    if (existsNoFollow(journal)) {
      std::string text;
      try {
        text = base::readInputFile(journal, kMarkerCap);
      } catch (const base::InputFileError& e) {
        throw OutputError(std::string(e.what()) + "; refusing the folder");
      }
      rollForward(target_, parseJournal(text, journal));
    }
    classifyEntries(shown, entries, force, inputs);
    // Only once every check has passed: what killed runs left, where it is provably theirs.
    removeStale(parent, "." + name + kStagingInfix, target_);
    removeStale(target_, kStagingInfix, target_);
    staging_ = whole_ ? parent / ("." + name + kStagingInfix + std::to_string(::getpid()))
                      : target_ / (kStagingInfix + std::to_string(::getpid()));
    if (existsNoFollow(staging_))
      throw OutputError("--out " + shown + ": " + staging_.string() +
                        " is in the way (it is named like this run's staging folder and is not "
                        "provably spacearm's); move it away");
    if (::mkdir(staging_.c_str(), 0777) != 0)
      throw OutputError("--out " + shown + ": cannot create " + staging_.string() + ": " +
                        std::strerror(errno));
    base::writeWholeFile(staging_ / kStamp, stampText(::getpid()));
  } catch (...) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    if (created_target_) ::rmdir(target_.c_str());
    throw;
  }
}

void OutputStaging::classifyEntries(const std::string& shown,
                                    const std::vector<std::string>& entries, bool force,
                                    const std::vector<fs::path>& inputs) {
  const std::optional<OutputManifest> marker = readMarker(target_ / kOutputMarker);
  if (marker) previous_ = *marker;
  std::vector<std::string> users, user_folders;
  std::vector<std::pair<std::string, std::string>> changed;  // ours once, changed since
  for (const std::string& n : sortedEntries(target_, shown)) {
    if (n == kOutputMarker) continue;
    // A killed run's staging folder, provably spacearm's: removed once the checks pass.
    if (const long pid = stagingPid(n, kStagingInfix);
        pid > 0 && provenStaleStaging(target_ / n, pid))
      continue;
    if (removedBookkeeping(target_, n)) continue;
    std::string why;
    if (previous_.lists(n) && entryIsAsWritten(target_, n, previous_, &why, &memo_)) {
      ours_.push_back(n);
      continue;
    }
    if (previous_.lists(n)) changed.emplace_back(n, why);
    users.push_back(n);
    if (isFolderNoFollow(target_ / n))
      user_folders.push_back(n);
    else
      user_files_.push_back(n);
  }
  if (!users.empty() && !marker && !force)
    throw OutputError("--out " + shown + ": the folder holds files spacearm did not " + "write (" +
                      someOf(users) + "); choose a new or empty folder, or pass " +
                      "--force to write beside them (they are then left as they are)");
  refuseReplacingTheUsers(shown, entries, users, changed);
  for (const auto& n : ours_)
    if (const auto ro = readOnlyItem(target_, n))
      throw OutputError("--out " + shown + ": '" + base::terminalSafe(*ro) +
                        "' there is read-only (no write permission for anyone); spacearm leaves " +
                        "it as it is (chmod -R u+w it to let spacearm replace it)");
  refuseReplacingInputs(shown, target_, ours_, inputs);
  // Entry by entry where a whole-folder exchange would move what is not ours: folders of the
  // user's, the working folder of this process (and of the shell that started it), a mount.
  whole_ = user_folders.empty() && exchangeableFolder(target_);
}

OutputStaging::~OutputStaging() {
  if (!committed_ && !staging_.empty()) removeTree(staging_, "the staging folder");
  if (staging_lock_fd_ >= 0) ::close(staging_lock_fd_);
  if (!committed_ && created_target_) ::rmdir(target_.c_str());  // only if still empty
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void OutputStaging::write(const fs::path& relative, const std::string& bytes) {
  const fs::path path = staging_ / relative;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create " + (target_ / relative).parent_path().string() + ": " +
                             ec.message());
  base::writeWholeFile(path, bytes, base::Durability::kClosed, target_ / relative);
}

void OutputStaging::commit() {
  if (whole_)
    commitWhole();
  else
    commitEntries();
  committed_ = true;
}

void OutputStaging::commitWhole() {
  const OutputManifest fresh = manifestOfTree(staging_, {kOutputMarker, kStamp});
  base::writeWholeFile(staging_ / kOutputMarker, manifestText(fresh), base::Durability::kSynced);
  // The user's plain files go along as hard links (the same files), symbolic links as copies.
  for (const auto& f : user_files_) {
    const fs::path from = target_ / f, to = staging_ / f;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(from)))
      fs::copy_symlink(from, to, ec);
    else if (::link(from.c_str(), to.c_str()) != 0)
      fs::copy_file(from, to, ec);
    if (ec)
      throw std::runtime_error("cannot carry " + from.string() +
                               " into the new output: " + ec.message());
  }
  // Once exchanged, the staging folder is the target: locked by this run until it ends.
  staging_lock_fd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (staging_lock_fd_ >= 0) ::flock(staging_lock_fd_, LOCK_EX);
  base::syncFolder(staging_);
  if (!exchange(staging_, target_)) {
    // No atomic exchange on this file system: two renames, with the folder briefly absent.
    const fs::path aside = staging_.string() + "-old";
    renameOrThrow(target_, aside);
    renameOrThrow(staging_, target_);
    renameOrThrow(aside, staging_);
  }
  ::unlink((target_ / kStamp).c_str());
  // staging_ now holds the old output. What the user put there while this run was writing (or
  // replaced, as editors do) is not lost with it.
  removeOldOutput(staging_, target_, &memo_);
}

void OutputStaging::commitEntries() {
  const OutputManifest fresh = manifestOfTree(staging_, {kOutputMarker, kStamp});
  base::writeWholeFile(staging_ / kOutputMarker, manifestText(fresh), base::Durability::kSynced);
  base::syncFolder(staging_);
  Journal j;
  j.staging = staging_.filename().string();
  for (const auto& n : ours_)
    if (!fresh.lists(n)) j.removals.push_back(n);
  const fs::path journal = target_ / kJournal, tmp = target_ / kJournalTemporary;
  base::writeWholeFile(tmp, journalText(j), base::Durability::kSynced, journal);
  renameOrThrow(tmp, journal);
  base::syncFolder(target_);
  rollForward(target_, j);
}

}  // namespace spacearm::cli
