// A figure view's context for the templates.
#include "report/pages/FigureView.h"

namespace spacearm::report {

nlohmann::json toJson(const FigureView& v) {
  nlohmann::json j = {{"src", v.src},     {"alt", v.alt},       {"caption", v.caption},
                      {"width", v.width}, {"height", v.height}, {"density", v.density}};
  if (v.svg) j["svg"] = *v.svg;
  if (v.pdf) j["pdf"] = *v.pdf;
  return j;
}

nlohmann::json toJson(const std::vector<FigureView>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const FigureView& f : v) a.push_back(toJson(f));
  return a;
}

}  // namespace spacearm::report
