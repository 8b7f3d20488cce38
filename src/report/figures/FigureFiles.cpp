// The figure files: each figure as PNG (2x), SVG and PDF under a stem, with its caption.
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "base/JoinedText.h"
#include "graphics/plot/Output.h"
#include "report/figures/ComparisonFigures.h"
#include "report/figures/RunFigureCaptions.h"
#include "report/figures/RunFigures.h"

namespace spacearm::report {

using graphics::plot::Figure;

namespace {

std::string slug(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) && c < 0x80) {
      out.push_back(static_cast<char>(std::tolower(c)));
    } else if (!out.empty() && out.back() != '-') {
      out.push_back('-');
    }
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "metric" : out.substr(0, 40);
}

bool anyNaN(const MetricTable& t) {
  for (const auto& row : t.values)
    for (double v : row)
      if (!std::isfinite(v)) return true;
  return false;
}

WrittenFigure save(const Figure& fig, const graphics::plot::Fonts& fonts,
                   const std::filesystem::path& dir, const std::string& stem, std::string caption) {
  graphics::plot::saveFigure(fig, fonts, dir / stem);
  return {stem, stem + ".png", stem + ".svg", stem + ".pdf", std::move(caption)};
}

}  // namespace

std::vector<WrittenFigure> writeRunFigures(const sim::Trace& trace, const RunInfo& info,
                                           const graphics::plot::Fonts& fonts,
                                           const std::filesystem::path& out_dir) {
  std::vector<WrittenFigure> out;
  for (RunFigure which : allRunFigures()) {
    if (!hasFigure(which, trace, info)) continue;
    out.push_back(save(runFigure(which, trace, info), fonts, out_dir, figureStem(which),
                       drawnFigureCaption(which, trace, info)));
  }
  return out;
}

std::vector<WrittenFigure> writeComparisonFigures(const std::vector<LabeledTrace>& runs,
                                                  const std::string& case_name,
                                                  const std::vector<std::string>& stems,
                                                  const std::vector<MetricTable>& tables,
                                                  const graphics::plot::Fonts& fonts,
                                                  const std::filesystem::path& out_dir,
                                                  const std::vector<std::string>& joint_names) {
  std::vector<WrittenFigure> out;
  const std::string labels =
      base::joined(runs, ", ", [](const LabeledTrace& r) -> const std::string& { return r.label; });
  for (const auto& stem : stems) {
    const Quantity* q = findQuantity(stem);
    if (!q) throw std::invalid_argument("writeComparisonFigures: unknown quantity '" + stem + "'");
    bool all = !runs.empty();
    for (const auto& r : runs) {
      if (!r.trace) throw std::invalid_argument("writeComparisonFigures: a run has no trace");
      const std::string probe = q->per_joint ? stem + "2" : stem;
      all = all && r.trace->indexOf(probe) >= 0 && r.trace->indexOf("t") >= 0;
    }
    if (!all) continue;
    out.push_back(save(comparisonFigure(runs, stem, case_name, joint_names), fonts, out_dir,
                       "compare-" + slug(stem),
                       "The " + q->name + " of " + labels +
                           (case_name.empty() ? "" : " in the " + case_name + " case") + "."));
  }
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string num = (i + 1 < 10 ? "0" : "") + std::to_string(i + 1);
    out.push_back(save(
        metricBarsFigure(tables[i]), fonts, out_dir, "bars-" + num + "-" + slug(tables[i].metric),
        tables[i].metric + " of each controller (bars) in each case" +
            (anyNaN(tables[i]) ? "; no bar where the value was not measured." : ".")));
  }
  return out;
}

}  // namespace spacearm::report
