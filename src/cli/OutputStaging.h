// Writes a command's output so that a failed run leaves the previous output intact.
#pragma once

#include <filesystem>
#include <string>

namespace spacearm::cli {

// Files are written under a hidden staging folder beside the target; commit() moves each staged
// entry into place (replacing the old one), and a staging that is never committed is removed.
class OutputStaging {
 public:
  explicit OutputStaging(std::filesystem::path target);
  ~OutputStaging();
  OutputStaging(const OutputStaging&) = delete;
  OutputStaging& operator=(const OutputStaging&) = delete;

  // Writes `relative` (e.g. "case/trace.csv") into the staging folder.
  void write(const std::filesystem::path& relative, const std::string& bytes);
  void commit();
  // The staging folder itself, for writers that lay out a tree of their own.
  const std::filesystem::path& dir() const { return staging_; }

 private:
  std::filesystem::path target_, staging_;
};

}  // namespace spacearm::cli
