// The output manifest: walking a tree into one, its text, and checking a tree against it.
#include "cli/OutputManifest.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "base/InputFile.h"
#include "base/QuotedText.h"
#include "base/Sha256.h"
#include "cli/OutputStaging.h"

namespace spacearm::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHeader = "spacearm output 2";
// No file spacearm writes comes near this; a larger one is not ours.
constexpr std::uint64_t kMaxHashedFile = std::uint64_t{1} << 30;

struct Found {
  bool exists = false;
  bool folder = false;
  bool file = false;
  std::uint64_t size = 0;
  mode_t mode = 0;
  std::uint64_t dev = 0, ino = 0;
  std::int64_t mtime_ns = 0, ctime_ns = 0;
};

Found lstatOf(const fs::path& p) {
  struct stat st {};
  Found f;
  if (::lstat(p.c_str(), &st) != 0) return f;
  f.exists = true;
  f.folder = S_ISDIR(st.st_mode);
  f.file = S_ISREG(st.st_mode);
  f.size = static_cast<std::uint64_t>(st.st_size);
  f.mode = st.st_mode;
  f.dev = static_cast<std::uint64_t>(st.st_dev);
  f.ino = static_cast<std::uint64_t>(st.st_ino);
  f.mtime_ns = std::int64_t{st.st_mtim.tv_sec} * 1000000000 + st.st_mtim.tv_nsec;
  f.ctime_ns = std::int64_t{st.st_ctim.tv_sec} * 1000000000 + st.st_ctim.tv_nsec;
  return f;
}

std::string hashOf(const fs::path& p) {
  return base::sha256OfFile(p, kMaxHashedFile);
}

std::string hashOf(const fs::path& p, const Found& f, HashMemo* memo) {
  if (!memo) return hashOf(p);
  HashMemo::Seen& seen = memo->files[{f.dev, f.ino}];
  if (!seen.sha256.empty() && seen.size == f.size && seen.mtime_ns == f.mtime_ns &&
      seen.ctime_ns == f.ctime_ns)
    return seen.sha256;
  seen = HashMemo::Seen{f.size, f.mtime_ns, f.ctime_ns, hashOf(p)};
  return seen.sha256;
}

// The names in a folder, sorted (a walk in a fixed order gives the same manifest every time).
std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path().filename().string());
  if (ec) throw std::runtime_error("cannot list " + dir.string() + ": " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

void walk(const fs::path& root, const std::string& rel, OutputManifest& m) {
  const fs::path p = root / rel;
  if (const std::string why = plainNameProblem(p.filename().string()); !why.empty())
    throw std::runtime_error("output item " + base::terminalSafe(p.string()) + ": " + why);
  const Found f = lstatOf(p);
  if (f.folder) {
    m.items[rel] = ManifestItem{true, 0, ""};
    for (const auto& n : namesIn(p)) walk(root, rel + "/" + n, m);
  } else if (f.file) {
    m.items[rel] = ManifestItem{false, f.size, hashOf(p)};
  } else {
    throw std::runtime_error("output item " + p.string() +
                             " is neither a file nor a folder; spacearm writes only those");
  }
}

[[noreturn]] void badLine(const fs::path& file, int line, const std::string& why) {
  throw OutputError(file.string() + ":" + std::to_string(line) + ": " + why +
                    "; this is not a marker spacearm wrote, so the folder is refused (remove the "
                    "file only if the folder holds nothing of yours)");
}

bool isHex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

std::vector<std::string> OutputManifest::topEntries() const {
  std::vector<std::string> tops;
  for (const auto& [path, item] : items)
    if (path.find('/') == std::string::npos) tops.push_back(path);
  return tops;
}

std::string plainNameProblem(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name == "." || name == "..") return "'" + name + "' is not a plain name";
  if (name.size() > 255) return "a name over 255 bytes";
  if (name[0] == '.') return "'" + base::terminalSafe(name) + "' is a hidden name";
  for (unsigned char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '+';
    if (!ok)
      return "'" + base::terminalSafe(name) +
             "' holds a byte other than letters, digits, '.', '_', '-' and '+'";
  }
  return "";
}

OutputManifest manifestOfTree(const fs::path& root, const std::vector<std::string>& skip) {
  OutputManifest m;
  for (const auto& n : namesIn(root))
    if (std::find(skip.begin(), skip.end(), n) == skip.end()) walk(root, n, m);
  return m;
}

std::string manifestText(const OutputManifest& m) {
  std::string out = std::string(kHeader) + "\n";
  for (const auto& [path, item] : m.items) {
    if (item.folder)
      out += "d - - " + path + "\n";
    else
      out += "f " + std::to_string(item.size) + " " + item.sha256 + " " + path + "\n";
  }
  return out;
}

OutputManifest parseManifest(const std::string& text, const fs::path& file) {
  std::istringstream in(text);
  std::string line;
  int n = 1;
  if (!std::getline(in, line))
    badLine(file, 1, "empty (a marker's first line is \"" + std::string(kHeader) + "\")");
  if (line == "spacearm output 1")
    throw OutputError(file.string() +
                      ":1: a marker of an earlier spacearm, which recorded the names of its "
                      "entries but not what they held, so they cannot be told from files of "
                      "yours; move what you want to keep out of the folder and remove it (or "
                      "choose another --out)");
  if (line != kHeader) badLine(file, 1, "the first line is not \"" + std::string(kHeader) + "\"");
  OutputManifest m;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream fields(line);
    std::string type, size, hash, path, extra;
    if (!(fields >> type >> size >> hash >> path) || (fields >> extra))
      badLine(file, n, "expected 'TYPE SIZE SHA256 PATH'");
    ManifestItem item;
    if (type == "d") {
      item.folder = true;
      if (size != "-" || hash != "-") badLine(file, n, "a folder's size and hash are '-'");
    } else if (type == "f") {
      if (size.empty() || size.size() > 19 ||
          !std::all_of(size.begin(), size.end(), [](char c) { return c >= '0' && c <= '9'; }))
        badLine(file, n, "the size is not a whole number of bytes");
      item.size = std::stoull(size);
      if (!isHex64(hash)) badLine(file, n, "the hash is not 64 lower-case hex digits");
      item.sha256 = hash;
    } else {
      badLine(file, n, "the type is '" + base::terminalSafe(type) + "', not 'f' or 'd'");
    }
    std::size_t start = 0;
    while (true) {
      const std::size_t slash = path.find('/', start);
      const std::string part = path.substr(start, slash - start);
      if (const std::string why = plainNameProblem(part); !why.empty())
        badLine(file, n, "entry '" + base::terminalSafe(path) + "': " + why);
      if (slash == std::string::npos) break;
      if (!m.items.count(path.substr(0, slash)) || !m.items[path.substr(0, slash)].folder)
        badLine(file, n, "entry '" + path + "' comes before its folder");
      start = slash + 1;
    }
    if (!m.items.emplace(path, item).second)
      badLine(file, n, "entry '" + path + "' is listed twice");
  }
  return m;
}

bool entryIsAsWritten(const fs::path& root, const std::string& top, const OutputManifest& m,
                      std::string* why, HashMemo* memo) {
  const auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  std::vector<std::string> todo = {top};
  while (!todo.empty()) {
    const std::string rel = todo.back();
    todo.pop_back();
    const auto it = m.items.find(rel);
    if (it == m.items.end())
      return fail("'" + base::terminalSafe(rel) + "' was not written by spacearm");
    const Found f = lstatOf(root / rel);
    if (!f.exists) continue;
    if (it->second.folder) {
      if (!f.folder) return fail("'" + rel + "' was a folder and is no longer one");
      for (const auto& n : namesIn(root / rel)) todo.push_back(rel + "/" + n);
    } else {
      if (!f.file) return fail("'" + rel + "' was a file and is no longer a plain one");
      if (f.size != it->second.size || hashOf(root / rel, f, memo) != it->second.sha256)
        return fail("'" + rel + "' has changed since spacearm wrote it");
    }
  }
  return true;
}

std::optional<std::string> readOnlyItem(const fs::path& root, const std::string& top) {
  std::vector<std::string> todo = {top};
  while (!todo.empty()) {
    const std::string rel = todo.back();
    todo.pop_back();
    const Found f = lstatOf(root / rel);
    if (!f.exists) continue;
    if ((f.mode & 0222) == 0) return rel;
    if (f.folder)
      for (const auto& n : namesIn(root / rel)) todo.push_back(rel + "/" + n);
  }
  return std::nullopt;
}

}  // namespace spacearm::cli
