// The per-run figures each law has a meaning for.
#include "report/figures/RunFigureChoice.h"

#include "control/ControllerKind.h"

namespace spacearm::report {

namespace {

// The traits of the law a run names (a run folder may name one this program does not know: it
// has none of them).
const control::ControllerTraits* traitsNamed(const std::string& controller) {
  const std::optional<control::ControllerKind> kind = control::controllerKindNamed(controller);
  return kind ? &control::traitsOf(*kind) : nullptr;
}

// The figure's name in a sentence.
const char* label(RunFigure which) {
  switch (which) {
    case RunFigure::Gains:
      return "Fig. 8 (gains)";
    case RunFigure::Trajectory:
      return "Fig. 9 (trajectory)";
    case RunFigure::Error:
      return "Fig. 10 (error)";
    case RunFigure::Torque:
      return "Fig. 11 (torque)";
    case RunFigure::SlidingSurface:
      return "Fig. 12 (sliding surface)";
    case RunFigure::Lyapunov:
      return "Fig. 13 (V and V_M)";
    case RunFigure::LyapunovRate:
      return "Fig. 14 (dV/dt and dV_M/dt)";
    case RunFigure::Disturbance:
      return "Fig. 15 (disturbance)";
    case RunFigure::BaseAttitude:
      return "the base attitude figure";
    case RunFigure::EndEffectorPath:
      return "the end-effector path";
    case RunFigure::PhasePortrait:
      return "the phase portrait";
  }
  return "";
}

}  // namespace

std::optional<std::string> figureLeftOutBecause(RunFigure which, const std::string& controller) {
  const control::ControllerTraits* traits = traitsNamed(controller);
  const bool open_loop = traits && traits->open_loop;
  switch (which) {
    case RunFigure::Gains:
      if (open_loop) return "an open-loop run has no controller";
      if (!traits || !traits->fuzzy_scheduled)
        return controller + " keeps its gains constant: there is no schedule to show";
      return std::nullopt;
    case RunFigure::SlidingSurface:
    case RunFigure::Lyapunov:
    case RunFigure::LyapunovRate:
      if (open_loop) return "an open-loop run has no controller";
      if (!traits || !traits->sliding_surface)
        return controller +
               " is not a sliding-mode law: its S, V and V_M are not quantities it acts on";
      return std::nullopt;
    case RunFigure::Trajectory:
    case RunFigure::Error:
    case RunFigure::Disturbance:
    case RunFigure::PhasePortrait:
      if (open_loop) return "an open-loop run has no reference, so no error";
      return std::nullopt;
    case RunFigure::Torque:
    case RunFigure::BaseAttitude:
    case RunFigure::EndEffectorPath:
      return std::nullopt;
  }
  return std::nullopt;
}

std::vector<RunFigure> applicableRunFigures(const std::string& controller, const sim::Trace& trace,
                                            const RunInfo& info) {
  std::vector<RunFigure> out;
  for (RunFigure which : allRunFigures())
    if (!figureLeftOutBecause(which, controller) && hasFigure(which, trace, info))
      out.push_back(which);
  return out;
}

std::vector<std::string> leftOutNotes(const std::string& controller) {
  // Figures of the same reason go into one sentence, in the order the reasons first appear.
  std::vector<std::pair<std::string, std::vector<RunFigure>>> groups;
  for (RunFigure which : allRunFigures()) {
    const auto why = figureLeftOutBecause(which, controller);
    if (!why) continue;
    auto it = groups.begin();
    while (it != groups.end() && it->first != *why) ++it;
    if (it == groups.end())
      groups.push_back({*why, {which}});
    else
      it->second.push_back(which);
  }
  std::vector<std::string> notes;
  for (const auto& [why, figures] : groups) {
    std::string names;
    for (std::size_t i = 0; i < figures.size(); ++i)
      names += std::string(i == 0                    ? ""
                           : i + 1 == figures.size() ? " or "
                                                     : ", ") +
               label(figures[i]);
    notes.push_back("No " + names + " for " + controller + ": " + why + ".");
  }
  return notes;
}

}  // namespace spacearm::report
