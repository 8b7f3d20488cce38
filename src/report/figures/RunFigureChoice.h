// Which per-run figures a run gets: those its law has a meaning for, and why the others are left
// out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/ControllerFactory.h"
#include "report/figures/RunFigures.h"

namespace spacearm::report {

// Why a figure says nothing about a run of `controller` (nullopt: it applies). Every law's trace
// has the same columns (pid and ctc fill S, V, V_M and the gains by their own definitions, see
// control/Controller.h), so the columns alone do not tell: the sliding surface and the Lyapunov
// functions belong to the sliding-mode laws, the gains figure to the laws that schedule them.
// An open-loop run has no reference: no error, surface, Lyapunov function or gains.
// `law` names the law whose traits decide when it is not the controller itself (gjm-rmrc's joint
// law other than its default ctc: gjm-rmrc over fsmpid acts on fsmpid's S and gains).
std::optional<std::string> figureLeftOutBecause(RunFigure which, const std::string& controller,
                                                const std::string& law = "");

// The `law` of a run of `controller` with settings `c`: gjm-rmrc's joint law when it is not the
// default ctc, else "" (the controller's own traits decide).
std::string figureLaw(const control::ControllerSettings& c, const std::string& controller);

// The figures of allRunFigures() a run gets: those that apply (figureLeftOutBecause) and that
// its trace can draw (hasFigure).
std::vector<RunFigure> applicableRunFigures(const std::string& controller, const sim::Trace& trace,
                                            const RunInfo& info, const std::string& law = "");

// One sentence per reason of the figures left out of a run, in figure order, e.g. "No Fig. 12
// (sliding surface), Fig. 13 or Fig. 14 for pid: ...". Empty when none is left out for its law.
std::vector<std::string> leftOutNotes(const std::string& controller, const std::string& law = "");

}  // namespace spacearm::report
