// The report's choice of run, size and camera for a case's arm frames.
#include "report/frames/CaseFrames.h"

namespace spacearm::report {

ArmFrameOptions caseFrameOptions(const scenario::Scenario& sc) {
  ArmFrameOptions still;
  still.width = 480;
  still.height = 300;
  still.view = {sc.report.view, sc.report.view_azimuth_deg, sc.report.view_elevation_deg};
  return still;
}

ArmFrameOptions caseAnimationOptions(const scenario::Scenario& sc) {
  ArmFrameOptions moving = caseFrameOptions(sc);
  moving.side_by_side = false;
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
