// Small pieces every section of the pages is made of: numbers as text, and saved figures.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "report/plot/Figure.h"
#include "report/plot/Fonts.h"

namespace spacearm::report {

// What a section says in place of its figures when the report is written without them.
inline constexpr const char* kNoFiguresHere = "No figures: this report was written without them.";

// x with `digits` decimals ("%.*f"), "—" when not finite.
std::string fixed(double x, int digits);
// x as "%.2e", "—" when not finite.
std::string sci(double x);

// A figure of a page: {"src", "alt", "caption"}.
nlohmann::json figureJson(const std::string& src, const std::string& alt,
                          const std::string& caption);

// Saves fig as dir/rel_dir/stem.{png,svg,pdf} and returns its figure entry (the PNG).
nlohmann::json saveFigureJson(const plot::Figure& fig, const plot::Fonts& fonts,
                              const std::filesystem::path& dir, const std::string& rel_dir,
                              const std::string& stem, const std::string& caption);

}  // namespace spacearm::report
