// The run cache's entries: keyed, checked when read (kind, key, length, SHA-256, then the
// payload's own bounds), written atomically, and the folder trimmed oldest first.
#include "report/cache/RunCache.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "base/AtomicFile.h"
#include "base/BuildInfo.h"
#include "base/InputFile.h"
#include "base/LoadedLibraries.h"
#include "base/Provenance.h"
#include "base/Sha256.h"
#include "graphics/render/OffscreenContext.h"
#include "graphics/render/RenderError.h"
#include "report/cache/RunRecord.h"
#include "scenario/ScenarioWriter.h"
#include "sim/Trace.h"

namespace spacearm::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kEntryExtension = ".run";
constexpr const char* kDrawnExtension = ".drawn";

bool entryExtension(const fs::path& ext) {
  return ext == kEntryExtension || ext == kDrawnExtension;
}

bool isHex(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// A temporary of an entry's atomic write (".KEY.run.tmp-PID-N") an hour old: its writer was
// killed before the rename.
bool leftTemporary(const fs::directory_entry& e) {
  const std::string name = e.path().filename().string();
  if (name.size() < 2 || name[0] != '.' ||
      (name.find(std::string(kEntryExtension) + ".tmp-") == std::string::npos &&
       name.find(std::string(kDrawnExtension) + ".tmp-") == std::string::npos))
    return false;
  std::error_code ec;
  const fs::file_time_type time = e.last_write_time(ec);
  return !ec && e.is_regular_file(ec) && !ec &&
         fs::file_time_type::clock::now() - time > std::chrono::hours(1);
}

}  // namespace

std::string programIdentity() {
  static const std::string libraries = [] {
    // The frames' bytes are llvmpipe's: OSMesa, which the program opens at its first frame, is
    // opened before the list is made. A machine without it keys its runs without it (and fails
    // at its first frame).
    try {
      graphics::render::openRenderLibraries();
    } catch (const graphics::render::RenderError&) {
    }
    return base::sha256Hex(base::loadedLibrariesText());
  }();
  return std::string("spacearm ") + base::kBuildVersion + " build " + base::kBuildType +
         " identity " + base::kBuildIdentity + " libraries " + libraries;
}

std::string runKeyText(const scenario::Scenario& sc, std::string_view what,
                       std::string_view program) {
  std::string text = std::string(kRunCacheHeader) + " key\nprogram " + std::string(program) +
                     "\nrun " + std::string(what) + "\nmax_wall_seconds " +
                     sim::formatNumber(sc.run.max_wall_seconds) + "\n";
  for (const auto* file : {&sc.urdf, &sc.estimate_urdf})
    if (*file)
      text += "urdf " + (*file)->source + " " + std::to_string((*file)->text.size()) + "\n" +
              (*file)->text + "\n";
  return text + "scenario\n" + scenario::resolvedScenarioToml(sc);
}

std::string cacheEntry(const std::string& key, std::string_view payload) {
  return std::string(kRunCacheHeader) + "\nkey " + key + "\npayload " +
         std::to_string(payload.size()) + " " + base::sha256Hex(payload) + "\n" +
         std::string(payload);
}

std::optional<std::string_view> entryPayload(std::string_view entry, const std::string& key) {
  const std::string head = std::string(kRunCacheHeader) + "\nkey " + key + "\npayload ";
  if (entry.substr(0, head.size()) != head) return std::nullopt;
  std::string_view rest = entry.substr(head.size());
  const std::size_t space = rest.find(' ');
  if (space == 0 || space == std::string_view::npos || space > 19) return std::nullopt;
  std::uint64_t length = 0;
  for (char c : rest.substr(0, space)) {
    if (c < '0' || c > '9') return std::nullopt;
    length = length * 10 + static_cast<std::uint64_t>(c - '0');
  }
  rest = rest.substr(space + 1);
  if (rest.size() < 65 || rest[64] != '\n' || !isHex(rest.substr(0, 64))) return std::nullopt;
  const std::string_view sha = rest.substr(0, 64);
  const std::string_view payload = rest.substr(65);
  if (payload.size() != length || base::sha256Hex(payload) != sha) return std::nullopt;
  return payload;
}

std::string runEntry(const std::string& key, const scenario::ControllerRun& run) {
  return cacheEntry(key, encodeRun(run));
}

std::optional<scenario::ControllerRun> runFromEntry(std::string_view entry,
                                                    const std::string& key) {
  const std::optional<std::string_view> payload = entryPayload(entry, key);
  if (!payload) return std::nullopt;
  try {
    return decodeRun(*payload);
  } catch (const std::exception&) {
    return std::nullopt;  // e.g. a trace of repeated column names: not ours
  }
}

RunCache::RunCache(fs::path dir, std::uint64_t max_bytes, std::string program)
    : dir_(std::move(dir)), max_bytes_(max_bytes), program_(std::move(program)) {}

std::string RunCache::keyOf(const scenario::Scenario& sc, std::string_view what) const {
  return base::sha256Hex(runKeyText(sc, what, program_));
}

std::string RunCache::partKey(std::string_view part,
                              const std::vector<std::string>& run_keys) const {
  std::string text = std::string(kRunCacheHeader) + " drawn part\nprogram " + program_ + "\npart " +
                     std::string(part) + "\n";
  for (const std::string& k : run_keys) text += "run " + k + "\n";
  return base::sha256Hex(text);
}

fs::path RunCache::entryPath(const std::string& key, bool drawn) const {
  return dir_ / (key + (drawn ? kDrawnExtension : kEntryExtension));
}

std::optional<std::string> RunCache::read(const std::string& key, bool drawn) const {
  try {
    // No entry is larger than the bound (none larger is written): a larger file is not ours.
    return base::readInputFile(entryPath(key, drawn), max_bytes_);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

template <class T>
std::optional<T> RunCache::counted(std::optional<T> value, const std::string& key, bool drawn) {
  if (!value) {
    ++(drawn ? part_misses_ : misses_);
    return value;
  }
  std::error_code ec;
  fs::last_write_time(entryPath(key, drawn), fs::file_time_type::clock::now(), ec);
  ++(drawn ? part_hits_ : hits_);
  return value;
}

std::optional<scenario::ControllerRun> RunCache::load(const std::string& key) {
  const std::optional<std::string> entry = read(key);
  return counted(entry ? runFromEntry(*entry, key) : std::nullopt, key);
}

std::optional<sweep::RunRow> RunCache::loadRow(const std::string& key) {
  const std::optional<std::string> entry = read(key);
  std::optional<std::string_view> payload;
  if (entry) payload = entryPayload(*entry, key);
  return counted(payload ? decodeSweepRow(*payload) : std::nullopt, key);
}

bool RunCache::loadTuning(const std::string& key, study::CaseTuning& t) {
  const std::optional<std::string> entry = read(key);
  std::optional<std::string_view> payload;
  if (entry) payload = entryPayload(*entry, key);
  const bool ok = payload && decodeTuning(*payload, t);
  return counted(ok ? std::optional<bool>(true) : std::nullopt, key).has_value();
}

void RunCache::storeTuning(const std::string& key, const study::CaseTuning& t) {
  if (t.failure.empty()) write(key, encodeTuning(t));
}

std::optional<std::vector<DrawnFile>> RunCache::loadFiles(const std::string& key) {
  const std::optional<std::string> entry = read(key, true);
  std::optional<std::string_view> payload;
  if (entry) payload = entryPayload(*entry, key);
  return counted(payload ? decodeDrawnFiles(*payload) : std::nullopt, key, true);
}

void RunCache::storeFiles(const std::string& key, const std::vector<DrawnFile>& files) {
  write(key, encodeDrawnFiles(files), true);
}

void RunCache::write(const std::string& key, std::string_view payload, bool drawn) {
  const std::string entry = cacheEntry(key, payload);
  if (entry.size() > max_bytes_) return;
  try {
    fs::create_directories(dir_);
    base::writeFileAtomic(entryPath(key, drawn), entry);
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> lock(problem_mutex_);
    if (write_problem_.empty()) write_problem_ = e.what();
  }
}

void RunCache::store(const std::string& key, const scenario::ControllerRun& run) {
  if (run.result.ok) write(key, encodeRun(run));
}

void RunCache::storeRow(const std::string& key, const sweep::RunRow& row) {
  if (row.ok) write(key, encodeSweepRow(row));
}

std::string RunCache::writeProblem() const {
  const std::lock_guard<std::mutex> lock(problem_mutex_);
  return write_problem_;
}

void RunCache::trim() {
  struct Entry {
    fs::path path;
    fs::file_time_type time;
    std::uintmax_t size;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e;
    if (leftTemporary(*it)) {
      fs::remove(it->path(), e);
      continue;
    }
    if (!entryExtension(it->path().extension()) || !it->is_regular_file(e) || e) continue;
    Entry entry{it->path(), it->last_write_time(e), it->file_size(e)};
    if (e) continue;
    total += entry.size;
    entries.push_back(std::move(entry));
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.time != b.time ? a.time < b.time : a.path < b.path;
  });
  for (const Entry& entry : entries) {
    if (total <= max_bytes_) break;
    std::error_code e;
    if (fs::remove(entry.path, e)) total -= entry.size;
  }
}

std::optional<fs::path> defaultCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "spacearm";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".cache" / "spacearm";
  return std::nullopt;
}

}  // namespace spacearm::report
