// SHA-256 through OpenSSL's libcrypto (SHA-NI where the processor has it): the output manifest
// hashes every file of a report twice a run, which a plain C++ loop made a visible cost.
#include "base/Sha256.h"

#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "base/InputFile.h"

namespace spacearm::base {

namespace {

std::string hexOf(const unsigned char* digest, unsigned int length) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 0xf];
  }
  return out;
}

}  // namespace

std::string sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1 ||
      length != 32)
    throw std::runtime_error("SHA-256: libcrypto failed");
  return hexOf(digest, length);
}

std::string sha256OfFile(const std::filesystem::path& path, std::uint64_t cap,
                         std::uint64_t* size) {
  checkInputFile(path, static_cast<std::size_t>(cap));  // a regular file within the cap
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputFileError(path.string() + ": cannot open: " + std::strerror(errno));
  const std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) {
    ::close(fd);
    throw std::runtime_error("SHA-256: libcrypto failed");
  }
  std::vector<char> buffer(256 * 1024);
  std::uint64_t total = 0;
  while (true) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw InputFileError(path.string() + ": cannot read: " + std::strerror(e));
    }
    if (n == 0) break;
    total += static_cast<std::uint64_t>(n);
    if (total > cap) {
      ::close(fd);
      throw InputFileError(path.string() + ": grew over its limit while it was read");
    }
    EVP_DigestUpdate(ctx.get(), buffer.data(), static_cast<std::size_t>(n));
  }
  ::close(fd);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(ctx.get(), digest, &length) != 1 || length != 32)
    throw std::runtime_error("SHA-256: libcrypto failed");
  if (size) *size = total;
  return hexOf(digest, length);
}

}  // namespace spacearm::base
