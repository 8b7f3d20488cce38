// Staged, all-or-nothing output that leaves the user's files alone.
#include "cli/OutputStaging.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace spacearm::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarkerHeader = "spacearm output 1";
constexpr const char* kStagingInfix = ".spacearm-staging-";

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// "NAME" and "NAME, NAME and 3 more": for messages.
std::string someOf(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 3; ++i) out += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > 3) out += " and " + std::to_string(names.size() - 3) + " more";
  return out;
}

// The entries a marker lists (empty when there is no marker or it is not one of ours).
std::vector<std::string> readMarker(const fs::path& file, bool& found) {
  std::ifstream in(file);
  std::string line;
  found = in && std::getline(in, line) && line == kMarkerHeader;
  std::vector<std::string> entries;
  while (found && std::getline(in, line))
    if (!line.empty()) entries.push_back(line);
  return entries;
}

void writeMarker(const fs::path& file, std::vector<std::string> entries) {
  std::sort(entries.begin(), entries.end());
  std::ofstream out(file, std::ios::binary);
  out << kMarkerHeader << "\n";
  for (const auto& e : entries) out << e << "\n";
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// The pid in a staging folder's name ("<prefix><pid>" or "<prefix><pid>-old"), or 0.
long stagingPid(const std::string& name, const std::string& prefix) {
  if (name.compare(0, prefix.size(), prefix) != 0) return 0;
  std::string rest = name.substr(prefix.size());
  if (rest.size() > 4 && rest.compare(rest.size() - 4, 4, "-old") == 0)
    rest.resize(rest.size() - 4);
  if (rest.empty() || rest.size() > 10 ||
      !std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return 0;
  return std::strtol(rest.c_str(), nullptr, 10);
}

bool processAlive(long pid) {
  return pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// Removes the staging folders named `prefix<pid>` in `dir` whose process is gone.
void removeStale(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const long pid = stagingPid(e.path().filename().string(), prefix);
    if (pid > 0 && !processAlive(pid) && fs::is_directory(fs::symlink_status(e.path(), ec)))
      fs::remove_all(e.path(), ec);
  }
}

// One rename that swaps two existing paths (false when the file system cannot do it).
bool exchange(const fs::path& a, const fs::path& b) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
  if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) return false;
  throw std::runtime_error("cannot move " + a.string() + " into place: " + std::strerror(errno));
}

bool insideOf(const fs::path& inner, const fs::path& outer) {
  const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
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

OutputStaging::OutputStaging(fs::path target, std::vector<std::string> entries, bool force)
    : target_(checkedOutputPath(target)) {
  const fs::path parent = target_.parent_path();
  const std::string name = target_.filename().string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw OutputError("--out " + target.string() + ": cannot create " + parent.string() + ": " +
                      ec.message());
  const fs::file_status status = fs::status(target_, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw OutputError("--out " + target.string() + ": exists and is not a folder");

  removeStale(parent, "." + name + kStagingInfix);
  if (fs::is_directory(status)) {
    removeStale(target_, kStagingInfix);
    bool has_marker = false;
    previous_entries_ = readMarker(target_ / kOutputMarker, has_marker);
    std::vector<std::string> users, user_folders;
    for (const auto& e : fs::directory_iterator(target_)) {
      const std::string n = e.path().filename().string();
      if (n == kOutputMarker || contains(previous_entries_, n) || stagingPid(n, kStagingInfix))
        continue;
      users.push_back(n);
      if (fs::is_directory(fs::symlink_status(e.path())))
        user_folders.push_back(n);
      else
        user_files_.push_back(n);
    }
    std::sort(users.begin(), users.end());
    if (!users.empty() && !has_marker && !force)
      throw OutputError("--out " + target.string() + ": the folder holds files spacearm did not " +
                        "write (" + someOf(users) + "); choose a new or empty folder, or pass " +
                        "--force to write beside them (they are then left as they are)");
    for (const auto& e : entries)
      if (contains(users, e))
        throw OutputError("--out " + target.string() + ": '" + e + "' there was not written by " +
                          "spacearm, and the output has an entry of that name; refusing to " +
                          "replace it (choose another --out, or rename the case)");
    // Entry by entry where a whole-folder exchange would move what is not ours: folders of the
    // user's, the working folder of this process (and of the shell that started it), a mount.
    struct stat st_target {
    }, st_parent{};
    const bool mount = ::stat(target_.c_str(), &st_target) == 0 &&
                       ::stat(parent.c_str(), &st_parent) == 0 &&
                       st_target.st_dev != st_parent.st_dev;
    const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
    whole_ = user_folders.empty() && !mount && !insideOf(cwd, target_);
  }
  staging_ = whole_ ? parent / ("." + name + kStagingInfix + std::to_string(::getpid()))
                    : target_ / (kStagingInfix + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec)
    throw OutputError("--out " + target.string() + ": cannot create " + staging_.string() + ": " +
                      ec.message());
}

OutputStaging::~OutputStaging() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
}

void OutputStaging::write(const fs::path& relative, const std::string& bytes) {
  const fs::path path = staging_ / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + (target_ / relative).string());
}

void OutputStaging::commit() {
  if (whole_)
    commitWhole();
  else
    commitEntries();
  committed_ = true;
}

void OutputStaging::commitWhole() {
  std::vector<std::string> ours;
  for (const auto& e : fs::directory_iterator(staging_)) ours.push_back(e.path().filename());
  writeMarker(staging_ / kOutputMarker, ours);
  if (!fs::exists(fs::symlink_status(target_))) {
    fs::rename(staging_, target_);
    return;
  }
  // The user's plain files go along as hard links (the same files), symbolic links as copies.
  for (const auto& f : user_files_) {
    const fs::path from = target_ / f, to = staging_ / f;
    if (fs::is_symlink(fs::symlink_status(from)))
      fs::copy_symlink(from, to);
    else if (::link(from.c_str(), to.c_str()) != 0)
      fs::copy_file(from, to);
  }
  if (!exchange(staging_, target_)) {
    // No atomic exchange on this file system: two renames, with the folder briefly absent.
    const fs::path aside = staging_.string() + "-old";
    fs::rename(target_, aside);
    fs::rename(staging_, target_);
    fs::rename(aside, staging_);
  }
  // staging_ now holds the old output. What the user put there while this run was writing (or
  // replaced, as editors do) is not lost with it.
  for (const auto& e : fs::directory_iterator(staging_)) {
    const std::string n = e.path().filename();
    if (n == kOutputMarker || contains(previous_entries_, n)) continue;
    const fs::path now = target_ / n;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(now)) || !fs::equivalent(e.path(), now, ec))
      fs::rename(e.path(), now, ec);
  }
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputStaging::commitEntries() {
  std::vector<std::string> ours;
  for (const auto& e : fs::directory_iterator(staging_)) ours.push_back(e.path().filename());
  // The pages last, so that a reader who sees the new index finds every page it links.
  std::sort(ours.begin(), ours.end(), [](const std::string& a, const std::string& b) {
    auto rank = [](const std::string& n) { return n == "index.html" ? 2 : n == "summary.json"; };
    return std::make_pair(rank(a), a) < std::make_pair(rank(b), b);
  });
  const fs::path displaced = staging_ / ".displaced";
  fs::create_directories(displaced);
  for (const auto& n : ours) {
    const fs::path from = staging_ / n, to = target_ / n;
    if (!fs::exists(fs::symlink_status(to))) {
      fs::rename(from, to);
    } else if (!exchange(from, to)) {
      if (fs::is_directory(fs::symlink_status(to))) fs::rename(to, displaced / n);
      fs::rename(from, to);
    }
  }
  // Entries of the previous output that this one does not have.
  for (const auto& n : previous_entries_)
    if (!contains(ours, n) && fs::exists(fs::symlink_status(target_ / n)))
      fs::rename(target_ / n, displaced / n);
  writeMarker(staging_ / kOutputMarker, ours);
  fs::rename(staging_ / kOutputMarker, target_ / kOutputMarker);
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

}  // namespace spacearm::cli
