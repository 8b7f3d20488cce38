// Numbers as page text, and figures saved with their page entry.
#include "report/sections/SectionParts.h"

#include <cmath>
#include <cstdio>

#include "graphics/plot/Output.h"
#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureSlots.h"
#include "report/pages/FigureContext.h"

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

std::string shortNumber(double x) {
  if (!std::isfinite(x)) return "—";
  if (x == 0) return "0";
  char buf[64];
  const double a = std::abs(x);
  if (a >= 9999.5) {  // "%.4g" would write 1e+04
    std::snprintf(buf, sizeof buf, "%.0f", x);
  } else if (a >= 1e-3) {
    std::snprintf(buf, sizeof buf, "%.4g", x);
  } else {
    int exp10 = static_cast<int>(std::floor(std::log10(a)));
    double mantissa = x / std::pow(10.0, exp10);
    // 9.996e-5 rounds to "10.00": carry it into the exponent.
    if (std::abs(mantissa) >= 9.995) {
      mantissa /= 10;
      ++exp10;
    }
    std::snprintf(buf, sizeof buf, "%.2f \u00d7 10", mantissa);
    return graphics::plot::withUnicodeMinus(buf) + graphics::plot::superscript(exp10);
  }
  return graphics::plot::withUnicodeMinus(buf);
}

FigureView plotFigure(const std::filesystem::path& page_dir, const std::string& src,
                      const std::string& alt, const std::string& caption) {
  return figureContext(page_dir, src, alt, caption, kFigureDensity);
}

FigureView saveFigureView(const graphics::plot::Figure& fig, const graphics::plot::Fonts& fonts,
                          const std::filesystem::path& dir, const std::string& rel_dir,
                          const std::string& stem, const std::string& caption) {
  graphics::plot::saveFigure(fig, fonts, dir / rel_dir / stem, kFigureDensity);
  return plotFigure(dir, rel_dir + "/" + stem + ".png", fig.title, caption);
}

}  // namespace spacearm::report
