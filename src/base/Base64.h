// Base64 (RFC 4648, with padding) of bytes: how a page embeds binary arrays in its text.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace spacearm::base {

std::string base64(const void* bytes, std::size_t size);

// The float32 values (little-endian, as x86 and a browser's Float32Array read them) in base64.
std::string base64Floats(const std::vector<float>& values);

}  // namespace spacearm::base
