// One figure of a page as the pages show it: its image, its CSS size and the files beside it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spacearm::report {

// Pages.h's "fig": the image (relative to its page), its CSS size in px (pixels / density), and
// the same figure as SVG and PDF when they are beside it.
struct FigureView {
  std::string src, alt, caption;
  long width = 0, height = 0;
  double density = 1;
  std::optional<std::string> svg, pdf;
};

nlohmann::json toJson(const FigureView& v);
nlohmann::json toJson(const std::vector<FigureView>& v);  // an array, empty or not

}  // namespace spacearm::report
