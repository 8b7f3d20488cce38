// The report's choice of run, size and camera for a case's arm frames.
#include "report/frames/CaseFrames.h"

#include "graphics/render/Filmstrip.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

// Drawn 1:1 for the page's slots (figures/FigureSlots.h): the still frame's two views and their
// gap, and the filmstrip's six tiles with its padding and gaps, fill a full slot; the animation's
// one view a half slot. Their captions are then their size in px on the page.
ArmFrameOptions caseFrameOptions(const scenario::Scenario& sc) {
  ArmFrameOptions still;
  still.width = (static_cast<int>(kFullSlot) - still.gap_px) / 2;
  still.height = still.width * 5 / 8;
  // The filmstrip: six tiles, each in a 1 px border, with its padding and gaps.
  const graphics::render::FilmstripStyle strip;
  still.tile_width = (static_cast<int>(kFullSlot) - 2 * strip.paddingPx - 5 * strip.gapPx) / 6 - 2;
  still.tile_height = still.tile_width * 5 / 8;
  // 2 x 2 supersampling in place of 4x MSAA: the same edges, at a third of llvmpipe's cost.
  still.samples = 1;
  still.supersample = 2;
  still.view = {sc.report.view, sc.report.view_azimuth_deg, sc.report.view_elevation_deg};
  return still;
}

ArmFrameOptions caseAnimationOptions(const scenario::Scenario& sc) {
  ArmFrameOptions moving = caseFrameOptions(sc);
  // One view overlaying the DEM on the free-floating system halves the animation's cost.
  moving.side_by_side = false;
  moving.width = static_cast<int>(kHalfSlot);
  moving.height = moving.width * 5 / 8;
  moving.animation_frames = 36;
  moving.animation_fps = 9;
  return moving;
}

const scenario::ControllerRun* framedRun(const std::vector<scenario::ControllerRun>& runs) {
  const scenario::ControllerRun* run = nullptr;
  for (const auto& r : runs)
    if (r.result.ok && (!run || r.controller == kFramedController)) run = &r;
  return run;
}

}  // namespace spacearm::report
