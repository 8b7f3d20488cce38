// Base64 encoding.
#include "base/Base64.h"

#include <cstdint>

namespace spacearm::base {

std::string base64(const void* bytes, std::size_t size) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const std::uint8_t*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t n = (std::uint32_t{p[i]} << 16) |
                            (i + 1 < size ? std::uint32_t{p[i + 1]} << 8 : 0) |
                            (i + 2 < size ? std::uint32_t{p[i + 2]} : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[n & 63] : '=';
  }
  return out;
}

std::string base64Floats(const std::vector<float>& values) {
  static_assert(sizeof(float) == 4, "float32");
  // The program is built for little-endian targets only (x86-64, aarch64), as Float32Array reads.
  return base64(values.data(), values.size() * sizeof(float));
}

}  // namespace spacearm::base
