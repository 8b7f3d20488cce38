// The temporary beside the target, written, closed and renamed; removed on every failure.
#include "base/AtomicFile.h"

#include "base/CheckedWrite.h"

#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <system_error>

namespace spacearm::base {

namespace fs = std::filesystem;

namespace {

// Unique among the threads and processes writing into one folder at once.
fs::path temporaryBeside(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  return dir / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                std::to_string(counter++));
}

void removeQuietly(const fs::path& p) {
  std::error_code ignored;
  fs::remove(p, ignored);
}

}  // namespace

void writeFileAtomic(const fs::path& path, std::string_view bytes) {
  const fs::path tmp = temporaryBeside(path);
  base::writeWholeFile(tmp, bytes, base::Durability::kClosed, path);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    removeQuietly(tmp);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

}  // namespace spacearm::base
