// The one file `figure` and `frame` write: where it goes (--out FILE, --out FOLDER/, or the
// working folder) and the atomic write.
#pragma once

#include <filesystem>
#include <string>

namespace spacearm::cli {

// --out as given: "" is `default_name` in the working folder; an existing folder (or a path
// ending in "/") takes `default_name` inside it. Throws std::runtime_error naming --out when its
// folder does not exist.
std::filesystem::path outputFile(const std::string& out, const std::string& default_name);

// Writes the file through a temporary in its folder and a rename (a reader sees the old file or
// the new one); nothing else in the folder is touched.
void writeOutputFile(const std::filesystem::path& file, const std::string& bytes);

}  // namespace spacearm::cli
