// The arm frames a case gets in the report: which run, at which size and camera. Shared with
// `spacearm frame`, so that its frame is the report's pixel for pixel.
#pragma once

#include <string>
#include <vector>

#include "report/frames/ArmFrames.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::report {

// The controller whose run gets the frames when it is listed: the paper's own.
inline constexpr control::ControllerKind kFramedController = control::ControllerKind::Fsmpid;

// The still frame and the filmstrip: the two systems side by side, filling a full slot, in
// the scenario's [report] view.
ArmFrameOptions caseFrameOptions(const scenario::Scenario& sc);
// The animation: the DEM overlaid on the free-floating system in one view of a half slot,
// which halves its cost (36 frames of it are most of a case's rendering time).
ArmFrameOptions caseAnimationOptions(const scenario::Scenario& sc);

// The run that gets the frames: the paper's controller's, else the first that finished; null
// when none finished.
const scenario::ControllerRun* framedRun(const std::vector<scenario::ControllerRun>& runs);

}  // namespace spacearm::report
