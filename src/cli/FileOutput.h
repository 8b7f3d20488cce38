// The one file `figure` and `frame` write: where it goes (--out FILE, --out FOLDER/, or the
// working folder) and the atomic write.
#pragma once

#include <filesystem>
#include <string>

namespace spacearm::cli {

// The --out that means the standard output.
inline constexpr const char* kStandardOutput = "-";

// --out as given: "" is `default_name` in the working folder; an existing folder (or a path
// ending in "/") takes `default_name` inside it; "-" is the standard output. Throws
// std::runtime_error naming --out when its folder does not exist.
std::filesystem::path outputFile(const std::string& out, const std::string& default_name);

// Writes a regular file through a temporary in its folder and a rename (a reader sees the old
// file or the new one); nothing else in the folder is touched. A symbolic link keeps being one:
// the file it points to is replaced. What is not a regular file (a device such as /dev/stdout, a
// pipe) is written in place, never replaced; "-" writes the standard output.
void writeOutputFile(const std::filesystem::path& file, const std::string& bytes);

// How a message names the output: the path, or "standard output".
std::string outputName(const std::filesystem::path& file);

}  // namespace spacearm::cli
