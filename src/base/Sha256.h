// SHA-256 (FIPS 180-4) of a byte string, as 64 hex digits: provenance and the output manifest.
#pragma once

#include <string>
#include <string_view>

namespace spacearm::base {

std::string sha256Hex(std::string_view bytes);

}  // namespace spacearm::base
