// Small pieces every section of the pages is made of: numbers as text, and saved figures.
#pragma once

#include <filesystem>
#include <string>

#include "graphics/plot/Figure.h"
#include "graphics/plot/Fonts.h"
#include "report/pages/FigureView.h"

namespace spacearm::report {

// What a section says in place of its figures when the report is written without them.
inline constexpr const char* kNoFiguresHere = "No figures: this report was written without them.";

// x with `digits` decimals ("%.*f"), "—" when not finite.
std::string fixed(double x, int digits);
// x as "%.2e", "—" when not finite.
std::string sci(double x);
// x to be read in a table: four significant digits, plain from 0.001 to 9999 ("0.01234",
// "12.35"), whole from 10000, "1.23 × 10⁻⁵" below 0.001, a real minus sign; "0", "—" when not
// finite.
std::string shortNumber(double x);

// A plot figure of the page in page_dir (src relative to it): pages/FigureContext.h's view,
// its PNG at kFigureDensity, its SVG and PDF beside it.
FigureView plotFigure(const std::filesystem::path& page_dir, const std::string& src,
                      const std::string& alt, const std::string& caption);

// Saves fig as dir/rel_dir/stem.{png,svg,pdf} and returns its figure view for the page in dir.
FigureView saveFigureView(const graphics::plot::Figure& fig, const graphics::plot::Fonts& fonts,
                          const std::filesystem::path& dir, const std::string& rel_dir,
                          const std::string& stem, const std::string& caption);

}  // namespace spacearm::report
