// PNG encoding of Images through the project's own PNG writer (report/raster/: the container
// written by hand around libdeflate) and decoding through Cairo's reader (no timestamps: same
// pixels, same bytes).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "report/render/Image.h"

namespace spacearm::render {

// Opaque images are written as 8-bit RGB, others as 8-bit RGBA.
std::vector<std::uint8_t> encodePng(const Image& image);
void writePng(const std::string& path, const Image& image);

Image decodePng(const std::vector<std::uint8_t>& bytes);
Image readPng(const std::string& path);

void writeFile(const std::string& path, const std::vector<std::uint8_t>& bytes);
std::vector<std::uint8_t> readFile(const std::string& path);

}  // namespace spacearm::render
