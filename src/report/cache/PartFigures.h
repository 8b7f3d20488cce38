// A drawn part's figures kept in the run cache: the key of the part, then each figure by its
// place in the report (docs/run-cache.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/FigureStore.h"
#include "report/ReportInput.h"
#include "report/cache/RunCache.h"
#include "sim/Trace.h"

namespace spacearm::report {

// The figures saveFigure draws while a part is written, kept one entry a figure under the part's
// key and the figure's stem relative to the report's folder (so a report written elsewhere finds
// them).
class PartFigures : public graphics::plot::FigureStore {
 public:
  PartFigures(RunCache& cache, std::filesystem::path report_dir, std::string part_key);
  std::optional<graphics::plot::FigureFiles> load(const std::filesystem::path& stem,
                                                  double png_scale) override;
  void store(const std::filesystem::path& stem, double png_scale,
             const graphics::plot::FigureFiles& files) override;

 private:
  std::string figureKey(const std::filesystem::path& stem, double png_scale) const;
  RunCache& cache_;
  std::filesystem::path dir_;
  std::string part_key_;
};

// The figures of one part read from and kept in the cache while the scope lives: none without a
// cache or without inputs (what the part is drawn from could not be keyed).
class PartFigureScope {
 public:
  // `part`: which part and its options; `inputs`: the keys of what it is drawn from.
  PartFigureScope(RunCache* cache, const std::filesystem::path& report_dir, const std::string& part,
                  const std::optional<std::vector<std::string>>& inputs);

 private:
  std::optional<PartFigures> figures_;
  graphics::plot::FigureStoreScope scope_;
};

// What a part's figures may depend on of the report's options: whether figures are drawn, and
// the framing. The other parts' flags (frames, animation, pages, the model section) decide which
// parts are written, never what a figure shows, so a report made again with --no-animation
// reads the same figures.
std::string partOptions(const ReportParts& parts, const ReportFraming& framing);

// The keys of a case's runs (as ReportRun kept them); none when a run failed (a failure may be
// the wall-time limit's, which no key holds, and what is drawn of a failed run follows it).
std::optional<std::vector<std::string>> caseRunKeys(const ReportCase& rc, const RunCache& cache);

// A record's key for a part drawn from it: the SHA-256 of its CSV text (every column and row).
std::string traceKey(const sim::Trace& trace);

}  // namespace spacearm::report
