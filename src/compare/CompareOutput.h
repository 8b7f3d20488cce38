// What `spacearm compare` shows of a Comparison: the terminal's table, compare.json, and the
// page with its images.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/Comparison.h"

namespace spacearm::compare {

// A compared value as the table and the page show it: a number in `digits` significant digits,
// a string as it is, anything else as JSON.
std::string valueText(const nlohmann::json& j, int digits);

// "1 run", "2 runs": n and the noun in the number n takes.
std::string countOf(std::size_t n, const char* one, const char* many);

// How much was compared: "2 runs, 52 metrics, 86 trace columns, 1 claim, 26 images compared".
std::string comparedText(const Comparison& c);

// One line saying whether anything moved and how much was compared, then a line for each thing
// that moved or is on one side only.
std::string comparisonText(const Comparison& c);

// compare.json: the settings, the counts, every change and one-sided entry.
nlohmann::json comparisonJson(const Comparison& c);

// The files of the output folder: index.html (self-contained: the style sheet inlined, no
// script, nothing remote) and, under images/, each moved image as baseline, new and amplified
// difference; by path relative to the folder.
std::vector<std::pair<std::string, std::string>> comparisonFiles(const Comparison& c);

// Where the page's copies of moved image `index` (of c.images) go: images/N-NAME-baseline.png,
// -new.png and -difference.png, NAME the image's path with '/' made '-'.
struct ImageFiles {
  std::string baseline, changed, difference;
};
ImageFiles imageFiles(std::size_t index, const std::string& path);

// The top-level entries comparisonFiles() writes.
std::vector<std::string> comparisonEntries();

}  // namespace spacearm::compare
