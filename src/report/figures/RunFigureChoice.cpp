// The per-run figures each law has a meaning for.
#include "report/figures/RunFigureChoice.h"

#include "base/JoinedText.h"
#include "control/ControllerKind.h"
#include "report/figures/RunFigureTable.h"

namespace spacearm::report {

namespace {

// The traits of the law a run names (a run folder may name one this program does not know: it
// has none of them).
const control::ControllerTraits* traitsNamed(const std::string& controller) {
  const std::optional<control::ControllerKind> kind = control::controllerKindNamed(controller);
  return kind ? &control::traitsOf(*kind) : nullptr;
}

// "Fig. 12 (sliding surface), Fig. 13 (V and V_M) or Fig. 14 (dV/dt and dV_M/dt)".
std::string listed(const std::vector<RunFigure>& figures) {
  const auto label = [](RunFigure which) { return runFigureRow(which).label; };
  const std::vector<RunFigure> before_last(figures.begin(), figures.end() - 1);
  return base::joined(before_last, ", ", label) + (before_last.empty() ? "" : " or ") +
         label(figures.back());
}

}  // namespace

std::optional<std::string> figureLeftOutBecause(RunFigure which, const std::string& controller,
                                                const std::string& law) {
  const std::string& judged = law.empty() ? controller : law;
  const control::ControllerTraits* traits = traitsNamed(judged);
  const bool open_loop = traits && traits->open_loop;
  switch (runFigureRow(which).law) {
    case LawNeed::GainSchedule:
      if (open_loop) return "an open-loop run has no controller";
      if (!traits || !traits->fuzzy_scheduled)
        return judged + " keeps its gains constant: there is no schedule to show";
      return std::nullopt;
    case LawNeed::SlidingSurface:
      if (open_loop) return "an open-loop run has no controller";
      if (!traits || !traits->sliding_surface)
        return judged +
               " is not a sliding-mode law: its S, V and V_M are not quantities it acts on";
      return std::nullopt;
    case LawNeed::Reference:
      if (open_loop) return "an open-loop run has no reference, so no error";
      return std::nullopt;
    case LawNeed::Any:
      return std::nullopt;
  }
  return std::nullopt;
}

std::string figureLaw(const control::ControllerSettings& c, const std::string& controller) {
  const bool own_joint_law = controller == control::nameOf(control::ControllerKind::GjmRmrc) &&
                             c.rmrc_joint_law != control::ControllerKind::Ctc;
  return own_joint_law ? control::nameOf(c.rmrc_joint_law) : "";
}

std::vector<RunFigure> applicableRunFigures(const std::string& controller, const sim::Trace& trace,
                                            const RunInfo& info, const std::string& law) {
  std::vector<RunFigure> out;
  for (RunFigure which : allRunFigures())
    if (!figureLeftOutBecause(which, controller, law) && hasFigure(which, trace, info))
      out.push_back(which);
  return out;
}

std::vector<std::string> leftOutNotes(const std::string& controller, const std::string& law) {
  // Figures of the same reason go into one sentence, in the order the reasons first appear.
  std::vector<std::pair<std::string, std::vector<RunFigure>>> groups;
  for (RunFigure which : allRunFigures()) {
    const auto why = figureLeftOutBecause(which, controller, law);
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
    notes.push_back("No " + listed(figures) + " for " + controller + ": " + why + ".");
  }
  return notes;
}

}  // namespace spacearm::report
