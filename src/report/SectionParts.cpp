// Numbers as page text, and figures saved with their page entry.
#include "report/SectionParts.h"

#include <cmath>
#include <cstdio>

#include "report/figures/FigureSlots.h"
#include "report/pages/FigureContext.h"
#include "report/plot/Output.h"

namespace spacearm::report {

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string sci(double x) {
  if (!std::isfinite(x)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

nlohmann::json figureJson(const std::filesystem::path& page_dir, const std::string& src,
                          const std::string& alt, const std::string& caption) {
  return figureContext(page_dir, src, alt, caption, kFigureDensity);
}

nlohmann::json saveFigureJson(const plot::Figure& fig, const plot::Fonts& fonts,
                              const std::filesystem::path& dir, const std::string& rel_dir,
                              const std::string& stem, const std::string& caption) {
  plot::saveFigure(fig, fonts, dir / rel_dir / stem, kFigureDensity);
  return figureJson(dir, rel_dir + "/" + stem + ".png", fig.title, caption);
}

}  // namespace spacearm::report
