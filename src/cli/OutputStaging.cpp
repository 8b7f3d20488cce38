// Staged, all-or-nothing output.
#include "cli/OutputStaging.h"

#include <unistd.h>
#include <fstream>
#include <stdexcept>

namespace spacearm::cli {

namespace fs = std::filesystem;

OutputStaging::OutputStaging(fs::path target) : target_(std::move(target)) {
  fs::create_directories(target_);
  staging_ = target_ / (".staging-" + std::to_string(::getpid()));
  fs::remove_all(staging_);
  fs::create_directories(staging_);
}

OutputStaging::~OutputStaging() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputStaging::write(const fs::path& relative, const std::string& bytes) {
  const fs::path path = staging_ / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + (target_ / relative).string());
}

void OutputStaging::commit() {
  // Top-level entries are swapped one by one: each is replaced whole by a rename.
  for (const auto& entry : fs::directory_iterator(staging_)) {
    const fs::path final_path = target_ / entry.path().filename();
    if (fs::is_directory(entry.path()) && fs::exists(final_path)) {
      const fs::path old = staging_.string() + ".old";
      fs::remove_all(old);
      fs::rename(final_path, old);
      fs::rename(entry.path(), final_path);
      fs::remove_all(old);
    } else {
      fs::rename(entry.path(), final_path);
    }
  }
}

}  // namespace spacearm::cli
