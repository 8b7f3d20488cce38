// The PNG, SVG and PDF surfaces, their byte streams and SVG id renumbering.
#include "graphics/plot/Output.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "base/AtomicFile.h"
#include "graphics/plot/Draw.h"
#include "graphics/plot/FigureStore.h"
#include "graphics/plot/Layout.h"
#include "graphics/raster/CairoImage.h"
#include "graphics/raster/SurfacePng.h"
#include "graphics/raster/Utf8.h"

namespace spacearm::graphics::plot {
namespace {

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void checkStatus(cairo_status_t s, const char* what) {
  if (s != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(s));
}

// Draws on a fresh context of surface, finishes it, and checks every status on the way.
void drawOn(cairo_surface_t* surface, const Figure& fig, const FigureLayout& layout,
            const Fonts& fonts, double scale) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  cairo_set_font_options(cr, fonts.options());
  drawFigure(cr, fig, layout, fonts);
  const cairo_status_t s = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  checkStatus(s, "drawing");
}

int devicePixels(double pt, double scale) {
  return static_cast<int>(std::ceil(pt * scale - 1e-9));
}

// Owns a cairo surface: destroyed on every way out.
using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

SurfacePtr owned(cairo_surface_t* s) {
  return SurfacePtr(s, cairo_surface_destroy);
}

SurfacePtr drawImageSurface(const Figure& fig, const FigureLayout& layout, const Fonts& fonts,
                            double scale) {
  if (!(scale > 0.0 && scale <= 16.0)) throw std::invalid_argument("render: scale in (0, 16]");
  SurfacePtr s = owned(cairo_image_surface_create(
      CAIRO_FORMAT_RGB24, devicePixels(layout.width, scale), devicePixels(layout.height, scale)));
  checkStatus(cairo_surface_status(s.get()), "image surface");
  drawOn(s.get(), fig, layout, fonts, scale);
  return s;
}

// Checks the vector surface (1 pt = 1 unit), draws on it and finishes it so that its stream is
// complete, checking every status.
void drawDocument(SurfacePtr s, const Figure& fig, const FigureLayout& layout, const Fonts& fonts,
                  const std::string& kind) {
  checkStatus(cairo_surface_status(s.get()), (kind + " surface").c_str());
  drawOn(s.get(), fig, layout, fonts, 1.0);
  cairo_surface_finish(s.get());
  checkStatus(cairo_surface_status(s.get()), ("finishing " + kind).c_str());
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// The outputs of a figure laid out once (saveFigure lays it out once for all three).
std::string pngOf(const Figure& fig, const FigureLayout& layout, const Fonts& fonts, double scale) {
  return raster::encodeSurfacePngConsuming(drawImageSurface(fig, layout, fonts, scale).get());
}

std::string svgOf(const Figure& fig, const FigureLayout& layout, const Fonts& fonts) {
  std::string out;
  SurfacePtr s =
      owned(cairo_svg_surface_create_for_stream(appendToString, &out, layout.width, layout.height));
  cairo_svg_surface_restrict_to_version(s.get(), CAIRO_SVG_VERSION_1_1);
  cairo_svg_surface_set_document_unit(s.get(), CAIRO_SVG_UNIT_PX);
  drawDocument(std::move(s), fig, layout, fonts, "SVG");
  return canonicalSvgIds(out);
}

std::string pdfOf(const Figure& fig, const FigureLayout& layout, const Fonts& fonts) {
  std::string out;
  SurfacePtr s =
      owned(cairo_pdf_surface_create_for_stream(appendToString, &out, layout.width, layout.height));
  // cairo 1.16 stamps /CreationDate with the current time unless told otherwise; a date
  // that is not ISO 8601 (here the empty string) makes it write none at all.
  cairo_pdf_surface_set_metadata(s.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(s.get(), CAIRO_PDF_METADATA_CREATOR, "spacearm");
  if (!fig.title.empty()) {
    cairo_pdf_surface_set_metadata(s.get(), CAIRO_PDF_METADATA_TITLE,
                                   raster::sanitizeUtf8(fig.title).c_str());
  }
  drawDocument(std::move(s), fig, layout, fonts, "PDF");
  return out;
}

}  // namespace

raster::Image renderImage(const Figure& fig, const Fonts& fonts, double scale) {
  return raster::fromCairoSurface(
      drawImageSurface(fig, layoutFigure(fig, fonts), fonts, scale).get());
}

std::string renderPng(const Figure& fig, const Fonts& fonts, double scale) {
  return pngOf(fig, layoutFigure(fig, fonts), fonts, scale);
}

std::string renderSvg(const Figure& fig, const Fonts& fonts) {
  return svgOf(fig, layoutFigure(fig, fonts), fonts);
}

std::string renderPdf(const Figure& fig, const Fonts& fonts) {
  return pdfOf(fig, layoutFigure(fig, fonts), fonts);
}

std::string canonicalSvgIds(std::string_view svg) {
  // cairo 1.16's SVG ids: "surfaceN" and "imageN" carry process-wide surface serials; the
  // others are numbered per document but are renumbered too, so the rule is one for all.
  static const char* const prefixes[] = {"surface", "image", "pattern", "mask", "clip", "glyph"};
  std::map<std::string, std::map<std::string, int>> seen;  // prefix -> old number -> new
  std::string out;
  out.reserve(svg.size());
  std::size_t i = 0;
  while (i < svg.size()) {
    // An id is introduced by id=" or referenced by #; look for one here.
    std::size_t start = std::string_view::npos;
    if (svg.compare(i, 4, "id=\"") == 0)
      start = i + 4;
    else if (svg[i] == '#')
      start = i + 1;
    if (start == std::string_view::npos) {
      out.push_back(svg[i++]);
      continue;
    }
    bool replaced = false;
    for (const char* prefix : prefixes) {
      const std::size_t plen = std::strlen(prefix);
      if (svg.compare(start, plen, prefix) != 0) continue;
      std::size_t j = start + plen;
      // The number: digits, and for glyphs "font-glyph" (only the font part is renumbered).
      const std::size_t num_begin = j;
      while (j < svg.size() && isDigit(svg[j])) ++j;
      if (j == num_begin) break;
      const std::string old(svg.substr(num_begin, j - num_begin));
      auto& m = seen[prefix];
      const auto [it, inserted] = m.emplace(old, static_cast<int>(m.size()));
      out.append(svg.substr(i, start - i));
      out += prefix;
      out += std::to_string(it->second);
      i = j;
      replaced = true;
      break;
    }
    if (!replaced) {
      out.append(svg.substr(i, start - i));
      i = start;
    }
  }
  return out;
}

SavedFigure saveFigure(const Figure& fig, const Fonts& fonts, const std::filesystem::path& stem,
                       double png_scale) {
  if (stem.has_parent_path()) std::filesystem::create_directories(stem.parent_path());
  SavedFigure out;
  out.png = stem;
  out.png += ".png";
  out.svg = stem;
  out.svg += ".svg";
  out.pdf = stem;
  out.pdf += ".pdf";
  FigureStore* store = currentFigureStore();
  std::optional<FigureFiles> files = store ? store->load(stem, png_scale) : std::nullopt;
  if (!files) {
    const FigureLayout layout = layoutFigure(fig, fonts);
    files = FigureFiles{pngOf(fig, layout, fonts, png_scale), svgOf(fig, layout, fonts),
                        pdfOf(fig, layout, fonts)};
    if (store) store->store(stem, png_scale, *files);
  }
  base::writeFileAtomic(out.png, files->png);
  base::writeFileAtomic(out.svg, files->svg);
  base::writeFileAtomic(out.pdf, files->pdf);
  return out;
}

}  // namespace spacearm::graphics::plot
