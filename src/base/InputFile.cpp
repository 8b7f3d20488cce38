// Bounded input files: open without blocking, fstat, then read what fstat promised.
#include "base/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace spacearm::base {

namespace {

std::string sizeText(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
  throw InputFileError(path.string() + ": " + reason);
}

// An open descriptor of a regular file no larger than cap, and its size.
int openChecked(const std::filesystem::path& path, std::size_t cap, std::size_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    fail(path, std::string("cannot read: ") + std::strerror(e));
  }
  const char* kind = S_ISDIR(st.st_mode)    ? "a folder"
                     : S_ISFIFO(st.st_mode) ? "a pipe (FIFO)"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : nullptr;
  if (kind != nullptr || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(path, std::string("is ") + (kind ? kind : "not a regular file") +
                   ", not a regular file; refusing to read it");
  }
  if (static_cast<std::size_t>(st.st_size) > cap) {
    ::close(fd);
    fail(path, "is " + std::to_string(st.st_size) + " bytes, over the limit of " + sizeText(cap) +
                   " for this kind of file");
  }
  size = static_cast<std::size_t>(st.st_size);
  return fd;
}

}  // namespace

std::size_t checkInputFile(const std::filesystem::path& path, std::size_t cap) {
  std::size_t size = 0;
  ::close(openChecked(path, cap, size));
  return size;
}

std::string readInputFile(const std::filesystem::path& path, std::size_t cap) {
  std::size_t size = 0;
  const int fd = openChecked(path, cap, size);
  std::string bytes;
  bytes.resize(size);
  std::size_t got = 0;
  // A file that grows while it is read is cut at cap + 1 bytes, and refused.
  while (true) {
    if (got == bytes.size()) {
      if (bytes.size() > cap) break;
      bytes.resize(std::min(cap + 1, bytes.size() + 65536));
    }
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      fail(path, std::string("cannot read: ") + std::strerror(e));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > cap) fail(path, "grew over the limit of " + sizeText(cap) + " while it was read");
  bytes.resize(got);
  return bytes;
}

}  // namespace spacearm::base
