// write(2) in a loop, then fsync(2) where asked and close(2), each checked.
#include "base/CheckedWrite.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace spacearm::base {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int error) {
  throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
}

}  // namespace

void writeWholeFile(const std::filesystem::path& path, std::string_view bytes,
                    Durability durability, const std::filesystem::path& shown) {
  const std::filesystem::path& named = shown.empty() ? path : shown;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(named, errno);
  const auto abandon = [&](int error) {
    ::close(fd);
    ::unlink(path.c_str());
    fail(named, error);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  if (durability == Durability::kSynced && ::fsync(fd) != 0) abandon(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(path.c_str());
    fail(named, error);
  }
}

void syncFolder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(dir, errno);
  const int ok = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (ok != 0 && error != EINVAL) fail(dir, error);
}

}  // namespace spacearm::base
