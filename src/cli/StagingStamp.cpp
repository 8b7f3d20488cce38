// Who made a staging folder, written into it and read back: the pid and the start time of the
// process, so that a killed run's folder is told from a live run's and from a reused pid's.
#include "cli/StagingStamp.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "base/InputFile.h"

namespace spacearm::cli {

namespace {

// The start time of a process in clock ticks since boot (field 22 of /proc/PID/stat), or "".
std::string processStartTime(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = all.rfind(')');
  if (close == std::string::npos) return "";
  std::istringstream fields(all.substr(close + 2));
  std::string f;
  for (int i = 3; i <= 22 && (fields >> f); ++i) {
  }
  return f;
}

}  // namespace

bool headedBy(const std::string& text, const std::string& header) {
  return text.rfind(header + "\n", 0) == 0;
}

bool ownerAlive(long pid, const std::optional<std::string>& start) {
  if (pid == ::getpid()) return true;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  return !start || processStartTime(pid) == *start;
}

std::string stampText(long pid) {
  return std::string(kStampHeader) + "\npid " + std::to_string(pid) + " start " +
         processStartTime(pid) + "\n";
}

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

bool provenStaleStaging(const std::filesystem::path& dir, long pid) {
  std::string text;
  try {
    text = base::readInputFile(dir / kStamp, 4096);
  } catch (const std::exception&) {
    return false;
  }
  if (!headedBy(text, kStampHeader)) return false;
  std::istringstream in(text.substr(text.find('\n') + 1));
  std::string pid_word, start_word, start;
  long stamped = 0;
  if (!(in >> pid_word >> stamped >> start_word) || pid_word != "pid" || start_word != "start" ||
      stamped != pid)
    return false;
  in >> start;
  return !ownerAlive(pid, start);
}

// A run killed between its staging folder's mkdir and its stamp's last byte leaves the folder
// empty, or holding a partial stamp alone: nothing anyone else wrote (no folder, no other file).
bool unfinishedStaging(const std::filesystem::path& p) {
  std::error_code ec;
  std::vector<std::filesystem::path> in;
  for (std::filesystem::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
    in.push_back(it->path());
  if (ec) return false;
  if (in.empty()) return true;
  if (in.size() != 1 || in[0].filename() != kStamp) return false;
  const std::filesystem::file_status st = std::filesystem::symlink_status(in[0], ec);
  if (ec || !std::filesystem::is_regular_file(st)) return false;
  const std::uintmax_t size = std::filesystem::file_size(in[0], ec);
  return !ec && size < 4096;
}

}  // namespace spacearm::cli
