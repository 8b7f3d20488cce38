// A part's figures in the run cache, and the keys of what parts are drawn from.
#include "report/cache/PartFigures.h"

#include "base/Sha256.h"
#include "control/ControllerKind.h"
#include "sim/Trace.h"

namespace spacearm::report {

namespace fs = std::filesystem;

PartFigures::PartFigures(RunCache& cache, fs::path report_dir, std::string part_key)
    : cache_(cache), dir_(std::move(report_dir)), part_key_(std::move(part_key)) {}

std::string PartFigures::figureKey(const fs::path& stem, double png_scale) const {
  return base::sha256Hex(part_key_ + "\nfigure " + stem.lexically_relative(dir_).generic_string() +
                         "\npng scale " + sim::formatNumber(png_scale) + "\n");
}

std::optional<graphics::plot::FigureFiles> PartFigures::load(const fs::path& stem,
                                                             double png_scale) {
  const std::optional<std::vector<DrawnFile>> kept = cache_.loadFiles(figureKey(stem, png_scale));
  if (!kept || kept->size() != 3 || (*kept)[0].name != "png" || (*kept)[1].name != "svg" ||
      (*kept)[2].name != "pdf")
    return std::nullopt;
  return graphics::plot::FigureFiles{(*kept)[0].bytes, (*kept)[1].bytes, (*kept)[2].bytes};
}

void PartFigures::store(const fs::path& stem, double png_scale,
                        const graphics::plot::FigureFiles& files) {
  cache_.storeFiles(figureKey(stem, png_scale),
                    {{"png", files.png}, {"svg", files.svg}, {"pdf", files.pdf}});
}

namespace {

std::optional<PartFigures> partFigures(RunCache* cache, const fs::path& report_dir,
                                       const std::string& part,
                                       const std::optional<std::vector<std::string>>& inputs) {
  if (!cache || !inputs) return std::nullopt;
  return std::optional<PartFigures>(std::in_place, *cache, report_dir,
                                    cache->partKey(part, *inputs));
}

}  // namespace

PartFigureScope::PartFigureScope(RunCache* cache, const fs::path& report_dir,
                                 const std::string& part,
                                 const std::optional<std::vector<std::string>>& inputs)
    : figures_(partFigures(cache, report_dir, part, inputs)),
      scope_(figures_ ? &*figures_ : nullptr) {}

std::string partOptions(const ReportParts& parts, const ReportFraming& framing) {
  const auto flag = [](bool b) { return b ? std::string(" 1") : std::string(" 0"); };
  return "figures" + flag(parts.figures) + " framing" + flag(framing.reproduction) +
         flag(framing.paper_sections);
}

std::optional<std::vector<std::string>> caseRunKeys(const ReportCase& rc, const RunCache& cache) {
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < rc.runs.size(); ++i) {
    if (!rc.runs[i].result.ok) return std::nullopt;
    keys.push_back(cache.keyOf(rc.scenario, control::nameOf(rc.scenario.controllers[i])));
  }
  return keys;
}

std::string traceKey(const sim::Trace& trace) {
  return base::sha256Hex(trace.toCsv());
}

}  // namespace spacearm::report
