// Reading a file the user names, bounded before it is parsed: a regular file of at most a stated
// size, never a pipe, a device or a loop of symbolic links.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace spacearm::base {

// An input that cannot be read as asked; what() names the file and the reason.
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The default bound on one input file (scenario, URDF, JSON, CSV, marker): 64 MiB.
inline constexpr std::size_t kDefaultInputCap = std::size_t{64} << 20;

// The whole content of `path`. Refused, before a byte is read, when it is not a regular file (a
// FIFO is opened without blocking, so it cannot hang the reader; a symbolic link to a device is
// a device) or is larger than `cap` bytes; the OS's reason is given when it cannot be opened
// or read. Throws InputFileError: "PATH: REASON".
std::string readInputFile(const std::filesystem::path& path, std::size_t cap = kDefaultInputCap);

// The same checks without reading: throws as readInputFile would, else returns the size.
std::size_t checkInputFile(const std::filesystem::path& path, std::size_t cap = kDefaultInputCap);

}  // namespace spacearm::base
