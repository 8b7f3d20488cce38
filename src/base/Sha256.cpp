// SHA-256 through OpenSSL's libcrypto (SHA-NI where the processor has it): the output manifest
// hashes every file of a report twice a run, which a plain C++ loop made a visible cost.
#include "base/Sha256.h"

#include <openssl/evp.h>

#include <stdexcept>

namespace spacearm::base {

std::string sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1 ||
      length != 32)
    throw std::runtime_error("SHA-256: libcrypto failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(64);
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 0xf];
  }
  return out;
}

}  // namespace spacearm::base
