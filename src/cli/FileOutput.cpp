// One output file, placed and written atomically.
#include "cli/FileOutput.h"

#include <stdexcept>

#include "report/files/AtomicFile.h"

namespace spacearm::cli {

namespace fs = std::filesystem;

fs::path outputFile(const std::string& out, const std::string& default_name) {
  if (out.empty()) return fs::path(default_name);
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
  files::writeFileAtomic(file, bytes);
}

}  // namespace spacearm::cli
