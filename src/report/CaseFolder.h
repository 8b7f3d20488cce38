// One case's folder: its runs' data and figures, its comparisons, its frames and its page's view.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Fonts.h"
#include "graphics/render/RendererCache.h"
#include "report/ReportInput.h"
#include "report/StageClock.h"
#include "report/pages/PageViews.h"
#include "scenario/Scenario.h"

namespace spacearm::report {

// Why the case's figures are drawn from its runs' full-rate records (which hold both sides of
// every zero-order-hold step), not their traces: a sampled law whose trace rows are further apart
// than its control period. Nullopt: they are drawn from the traces, and the records are not read.
std::optional<std::string> fullRateDrawingReason(const scenario::Scenario& sc);

// What one case contributes to the index and the summary.
struct CaseOutput {
  ScenarioSourceView scenario;       // summary.json's and the provenance's entry (with hashes)
  IndexCaseView index;               // its row of the index
  std::vector<nlohmann::json> runs;  // its runs' metrics, as metrics.json holds them
};

// A case's folder but its frames and its page: what the page and the index are made from.
struct CaseDraft {
  CaseOutput out;
  CasePageView page;  // the case page's content but its frames
};

// The writer's progress: (what, stage) as it starts each part, e.g. ("paper-step", Plot).
using PartProgress = std::function<void(const std::string&, ReportStage)>;

// Writes one case's data (trace.csv, metrics.json), its per-run figures, its comparisons and its
// resolved scenario under dir/folder.
CaseDraft writeCaseFolder(const ReportCase& rc, const std::string& folder,
                          const std::filesystem::path& dir, const graphics::plot::Fonts& fonts,
                          const PartProgress& progress, const ReportParts& parts,
                          const ReportFraming& framing = {});

class RunCache;

// The instants of the run the interactive replay holds (evenly spaced in time, nearest rows).
inline constexpr int kReplayInstants = 241;

// Draws the frames of the case's framed run (the paper's controller's, or the first that
// finished) into case_dir/frames/: the still frame, the filmstrip and, with_animation, the
// animation; with_replay, the replay's data (ArmFrames::replay) in the section. With a cache,
// when every run of the case finished, the files are the cache's when it has them under the key
// of the part and of the case's runs (else drawn and kept); the replay's data are made from the
// run either way. Returns the page's frames section; none when no run finished.
std::optional<FramesSectionView> drawCaseFrames(const ReportCase& rc,
                                                const std::filesystem::path& case_dir,
                                                graphics::render::RendererCache& renderers,
                                                bool with_animation, bool with_replay = false,
                                                RunCache* cache = nullptr);

}  // namespace spacearm::report
