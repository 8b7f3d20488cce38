// One output file, placed and written atomically.
#include "cli/FileOutput.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include "base/AtomicFile.h"

namespace spacearm::cli {

namespace fs = std::filesystem;

fs::path outputFile(const std::string& out, const std::string& default_name) {
  if (out.empty()) return fs::path(default_name);
  if (out == kStandardOutput) return fs::path(kStandardOutput);
  fs::path file(out);
  if (fs::is_directory(file) || out.back() == '/') file /= default_name;
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::is_directory(folder))
    throw std::runtime_error("--out " + out + ": the folder " + folder.string() +
                             " does not exist");
  if (fs::is_directory(file))
    throw std::runtime_error("--out " + out + ": " + file.string() + " is a folder");
  return file;
}

void writeOutputFile(const fs::path& file, const std::string& bytes) {
  if (file == kStandardOutput) {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("could not write to the standard output");
    return;
  }
  std::error_code ec;
  const fs::file_status target = fs::status(file, ec);  // through a symbolic link
  if (fs::exists(target) && !fs::is_regular_file(target)) {
    // Renaming over a device or a pipe would replace it with a plain file.
    std::ofstream f(file, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.flush();
    if (!f) throw std::runtime_error("could not write " + file.string());
    return;
  }
  if (fs::is_symlink(fs::symlink_status(file, ec)) && fs::exists(target)) {
    base::writeFileAtomic(fs::canonical(file), bytes);
    return;
  }
  base::writeFileAtomic(file, bytes);
}

std::string outputName(const fs::path& file) {
  return file == kStandardOutput ? std::string("the standard output") : file.string();
}

}  // namespace spacearm::cli
