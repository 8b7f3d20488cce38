// SHA-256 (FIPS 180-4) of a byte string, as 64 hex digits: provenance and the output manifest.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace spacearm::base {

std::string sha256Hex(std::string_view bytes);

// The SHA-256 of a file's content, read in 256 KiB pieces (a large file is never held whole);
// the file must be a regular one of at most `cap` bytes (else base::InputFileError, as
// readInputFile). `size`, if given, receives the number of bytes hashed.
std::string sha256OfFile(const std::filesystem::path& path, std::uint64_t cap,
                         std::uint64_t* size = nullptr);

}  // namespace spacearm::base
