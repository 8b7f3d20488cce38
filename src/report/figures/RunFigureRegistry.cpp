// The per-run figures by name: the closed-loop RunFigure set and the open-loop run's own figures.
#include "report/figures/RunFigureRegistry.h"

#include <algorithm>
#include <stdexcept>

#include "base/JoinedText.h"
#include "control/ControllerKind.h"
#include "report/figures/ModelFigures.h"
#include "report/figures/RunFigureChoice.h"
#include "report/figures/RunFigureTable.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::report {

namespace {

// The open-loop figures: name, title (as the figure's own, over one run of the comparison
// figure) and caption; "momentum" is the conservation figure, captioned by torqueFree.
struct OpenLoopEntry {
  const char* name;
  const char* title;
  const char* caption;
};
const OpenLoopEntry kOpenLoopFigures[] = {
    {"q", "Joint angles", "Joint angle of each active joint under the prescribed torques."},
    {"dq", "Joint rates", "Joint rate of each active joint under the prescribed torques."},
    {"momentum", "", ""},
    {"ke", "Kinetic energy", "Kinetic energy of the system: the joint torques do work on it."},
};

bool torqueFree(const scenario::Scenario& sc) {
  return std::all_of(sc.torques.begin(), sc.torques.end(), [](const sim::TorqueProfile& p) {
    return p.constant == 0 &&
           std::all_of(p.steps.begin(), p.steps.end(),
                       [](const auto& s) { return s.value == 0; }) &&
           std::all_of(p.sinusoids.begin(), p.sinusoids.end(),
                       [](const auto& s) { return s.amplitude == 0; });
  });
}

std::string momentumCaption(bool torque_free) {
  return torque_free
             ? "No torque acts: C0 should stay put and the angular momentum and kinetic energy "
               "stay constant; their drifts show the integration error."
             : "C0 and the angular momentum about it: the joint torques are internal, so both "
               "should stay constant; their drifts show the integration error.";
}

std::string validNames() {
  return base::joined(runFigureRegistry(), ", ",
                      [](const RegisteredFigure& f) -> const std::string& { return f.name; });
}

const RegisteredFigure& registered(const std::string& name) {
  for (const auto& f : runFigureRegistry())
    if (f.name == name) return f;
  throw std::invalid_argument("no figure '" + name + "' (the per-run figures: " + validNames() +
                              ")");
}

std::optional<RunFigure> closedLoopFigure(const std::string& name) {
  for (const RunFigureRow& row : runFigureTable())
    if (row.stem == name) return row.which;
  return std::nullopt;
}

// Throws unless the report draws `name` for this run; returns the closed-loop figure, if it is one.
std::optional<RunFigure> checkedFigure(const std::string& name, const scenario::Scenario& sc,
                                       const std::string& controller) {
  const RegisteredFigure& f = registered(name);
  const bool open_loop =
      control::controllerKindNamed(controller) == control::ControllerKind::OpenLoop;
  if (f.open_loop != open_loop)
    throw std::invalid_argument("figure '" + name + "' is drawn for " +
                                (f.open_loop ? "open-loop runs" : "closed-loop runs") +
                                " only, and this run is " + controller);
  if (open_loop) {
    const std::vector<std::string> names = openLoopFigureNames(sc);
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw std::invalid_argument("figure '" + name + "' is not drawn for " + sc.name +
                                  ": no torque acts, so the kinetic energy is constant");
    return std::nullopt;
  }
  const RunFigure which = *closedLoopFigure(name);
  if (const auto why = figureLeftOutBecause(which, controller, figureLaw(sc.control, controller)))
    throw std::invalid_argument("figure '" + name + "' is left out for " + controller + ": " +
                                *why);
  return which;
}

}  // namespace

const std::vector<RegisteredFigure>& runFigureRegistry() {
  static const std::vector<RegisteredFigure> registry = [] {
    std::vector<RegisteredFigure> r;
    for (const RunFigureRow& row : runFigureTable())
      r.push_back({row.stem, row.caption(RunInfo{}), false});
    for (const OpenLoopEntry& e : kOpenLoopFigures) {
      const std::string description =
          e.name == std::string("momentum")
              ? "C0 drift, angular momentum and kinetic energy of an open-loop run (their drifts "
                "show the integration error)."
              : std::string(e.caption);
      r.push_back({e.name, description, true});
    }
    return r;
  }();
  return registry;
}

RunInfo runInfoOf(const scenario::Scenario& sc, const std::string& controller) {
  RunInfo info;
  info.case_name = sc.name;
  info.controller = controller;
  info.delta = sc.control.sliding_mode.delta;
  info.disturbance_onset = scenario::disturbanceOnset(sc);
  info.joint_names = sc.system.joint_names;
  info.limits = scenario::jointLimits(sc);
  for (const auto& r : sc.references)
    for (const auto& e : r.edges()) info.reference_edges.push_back(e.time);
  std::sort(info.reference_edges.begin(), info.reference_edges.end());
  info.reference_edges.erase(std::unique(info.reference_edges.begin(), info.reference_edges.end()),
                             info.reference_edges.end());
  return info;
}

std::vector<std::string> openLoopFigureNames(const scenario::Scenario& sc) {
  std::vector<std::string> names;
  const bool free = torqueFree(sc);
  for (const OpenLoopEntry& e : kOpenLoopFigures)
    if (!(free && e.name == std::string("ke"))) names.push_back(e.name);
  return names;
}

graphics::plot::Figure drawRunFigure(const std::string& name, const scenario::Scenario& sc,
                                     const std::string& controller, const sim::Trace& trace) {
  if (const auto which = checkedFigure(name, sc, controller)) {
    const RunInfo info = runInfoOf(sc, controller);
    if (!hasFigure(*which, trace, info)) {
      const std::vector<std::string> missing = missingColumns(*which, trace);
      throw std::invalid_argument("figure '" + name + "' cannot be drawn for this run: " +
                                  (missing.empty() ? std::string("the case has no disturbance")
                                                   : "its trace has no column " + missing.front()));
    }
    return runFigure(*which, trace, info);
  }
  if (name == "momentum") return conservationFigure(trace, sc.name, torqueFree(sc));
  const std::vector<LabeledTrace> one = {
      {control::nameOf(control::ControllerKind::OpenLoop), &trace}};
  graphics::plot::Figure f = comparisonFigure(one, name, sc.name, sc.system.joint_names);
  for (const OpenLoopEntry& e : kOpenLoopFigures)
    if (e.name == name) f.title = std::string(e.title) + " \u2014 " + sc.name + ", open loop";
  for (auto& panel : f.panels) panel.legend = graphics::plot::LegendPlacement::Hidden;
  return f;
}

std::string runFigureCaption(const std::string& name, const scenario::Scenario& sc,
                             const std::string& controller) {
  if (const auto which = checkedFigure(name, sc, controller))
    return figureCaption(*which, runInfoOf(sc, controller));
  if (name == "momentum") return momentumCaption(torqueFree(sc));
  for (const OpenLoopEntry& e : kOpenLoopFigures)
    if (e.name == name) return e.caption;
  return "";
}

}  // namespace spacearm::report
