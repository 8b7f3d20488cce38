// A drawn part's files in a payload and back, every length and name checked when read.
#include "report/cache/DrawnFiles.h"

#include <algorithm>
#include <cstdint>

namespace spacearm::report {

namespace {

// A name a part writes in its own folder: no separator, no "." or "..", nothing unprintable.
bool plainFileName(std::string_view name) {
  return !name.empty() && name.size() <= 255 && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(),
                     [](char c) { return c > ' ' && c != '/' && c != '\\' && c != 0x7f; });
}

// The decimal number up to `end` of `text` (at most 19 digits), consumed with its end character.
std::optional<std::uint64_t> number(std::string_view& text, char end) {
  const std::size_t stop = text.find(end);
  if (stop == 0 || stop == std::string_view::npos || stop > 19) return std::nullopt;
  std::uint64_t n = 0;
  for (char c : text.substr(0, stop)) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + static_cast<std::uint64_t>(c - '0');
  }
  text.remove_prefix(stop + 1);
  return n;
}

bool consume(std::string_view& text, std::string_view prefix) {
  if (text.substr(0, prefix.size()) != prefix) return false;
  text.remove_prefix(prefix.size());
  return true;
}

}  // namespace

std::string encodeDrawnFiles(const std::vector<DrawnFile>& files) {
  std::string out = "files " + std::to_string(files.size()) + "\n";
  for (const DrawnFile& f : files)
    out += "file " + std::to_string(f.bytes.size()) + " " + f.name + "\n" + f.bytes;
  return out;
}

std::optional<std::vector<DrawnFile>> decodeDrawnFiles(std::string_view payload) {
  if (!consume(payload, "files ")) return std::nullopt;
  const std::optional<std::uint64_t> count = number(payload, '\n');
  if (!count || *count > 1000) return std::nullopt;
  std::vector<DrawnFile> files;
  for (std::uint64_t k = 0; k < *count; ++k) {
    if (!consume(payload, "file ")) return std::nullopt;
    const std::optional<std::uint64_t> length = number(payload, ' ');
    const std::size_t eol = payload.find('\n');
    if (!length || eol == std::string_view::npos) return std::nullopt;
    DrawnFile f{std::string(payload.substr(0, eol)), ""};
    payload.remove_prefix(eol + 1);
    if (!plainFileName(f.name) || payload.size() < *length) return std::nullopt;
    f.bytes = std::string(payload.substr(0, *length));
    payload.remove_prefix(*length);
    files.push_back(std::move(f));
  }
  if (!payload.empty()) return std::nullopt;
  return files;
}

}  // namespace spacearm::report
