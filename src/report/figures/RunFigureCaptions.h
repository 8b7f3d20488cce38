// The one-sentence captions of a closed-loop run's figures, in the paper's terms.
#pragma once

#include <string>

#include "report/figures/RunFigures.h"
#include "sim/Trace.h"

namespace spacearm::report {

std::string gainsCaption(const RunInfo& info);           // Fig. 8
std::string trajectoryCaption(const RunInfo& info);      // Fig. 9
std::string errorCaption(const RunInfo& info);           // Fig. 10
std::string torqueCaption(const RunInfo& info);          // Fig. 11
std::string slidingSurfaceCaption(const RunInfo& info);  // Fig. 12
std::string lyapunovCaption(const RunInfo& info);        // Fig. 13
std::string lyapunovRateCaption(const RunInfo& info);    // Fig. 14
std::string disturbanceCaption(const RunInfo& info);     // Fig. 15
std::string baseAttitudeCaption(const RunInfo& info);
std::string endEffectorPathCaption(const RunInfo& info);
std::string phasePortraitCaption(const RunInfo& info);
std::string externalWrenchCaption(const RunInfo& info);    // beyond the paper
std::string endEffectorErrorCaption(const RunInfo& info);  // a task run

// The caption of the figure as drawn for this trace: the 3-D variants (a tilting base, an end
// effector leaving the x-y plane) say what they show; else figureCaption.
std::string drawnFigureCaption(RunFigure which, const sim::Trace& trace, const RunInfo& info);

}  // namespace spacearm::report
