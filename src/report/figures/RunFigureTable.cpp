// The table of a closed-loop run's figures, and what the report asks of it.
#include "report/figures/RunFigureTable.h"

#include <stdexcept>

#include "report/figures/JointFigures.h"
#include "report/figures/PathFigures.h"
#include "report/figures/RunFigureCaptions.h"
#include "report/figures/ScalarFigures.h"
#include "report/figures/TaskFigures.h"
#include "report/figures/WrenchFigure.h"

namespace spacearm::report {

const std::vector<RunFigureRow>& runFigureTable() {
  using L = LawNeed;
  using R = RunFigure;
  static const std::vector<RunFigureRow> table = {
      {R::Gains, "fig08-gains", "Fig. 8 (gains)", L::GainSchedule,
       NeededColumns{{"t"}, {"Kp", "Kd", "Ki"}}, gainsCaption, jointTimeFigure},
      {R::Trajectory, "fig09-trajectory", "Fig. 9 (trajectory)", L::Reference,
       NeededColumns{{"t"}, {"qd", "q"}}, trajectoryCaption, jointTimeFigure},
      {R::Error, "fig10-error", "Fig. 10 (error)", L::Reference, NeededColumns{{"t"}, {"e"}},
       errorCaption, jointTimeFigure},
      {R::Torque, "fig11-torque", "Fig. 11 (torque)", L::Any, NeededColumns{{"t"}, {"tau"}},
       torqueCaption, jointTimeFigure},
      {R::SlidingSurface, "fig12-sliding-surface", "Fig. 12 (sliding surface)", L::SlidingSurface,
       NeededColumns{{"t"}, {"S"}}, slidingSurfaceCaption, jointTimeFigure},
      {R::Lyapunov, "fig13-lyapunov", "Fig. 13 (V and V_M)", L::SlidingSurface,
       NeededColumns{{"t", "V", "VM"}, {}}, lyapunovCaption, scalarTimeFigure},
      {R::LyapunovRate, "fig14-lyapunov-rate", "Fig. 14 (dV/dt and dV_M/dt)", L::SlidingSurface,
       NeededColumns{{"t", "dV", "dVM"}, {}}, lyapunovRateCaption, scalarTimeFigure},
      {R::Disturbance, "fig15-disturbance", "Fig. 15 (disturbance)", L::Reference,
       NeededColumns{{"t"}, {"e"}}, disturbanceCaption, jointTimeFigure, /*needs_onset=*/true},
      {R::BaseAttitude, "base-attitude", "the base attitude figure", L::Any,
       NeededColumns{{"t", "base_yaw"}, {}}, baseAttitudeCaption, scalarTimeFigure},
      {R::EndEffectorPath, "end-effector-path", "the end-effector path", L::Any,
       NeededColumns{{"ee_x", "ee_y"}, {}}, endEffectorPathCaption, endEffectorPathFigure},
      {R::PhasePortrait, "phase-portrait", "the phase portrait", L::Reference,
       NeededColumns{{}, {"e", "de"}}, phasePortraitCaption, phasePortraitFigure},
      {R::ExternalWrench, "external-wrench", "the external wrench figure", L::Any,
       NeededColumns{{"t"}, {}, {"F_ee_x", "F_base_x"}}, externalWrenchCaption, wrenchFigure},
      {R::EndEffectorError, "end-effector-error", "the end-effector error figure", L::Any,
       NeededColumns{{"t", "ee_x", "ee_y", "ee_z", "ee_d_x", "ee_d_y", "ee_d_z", "w_base_x",
                      "w_base_y", "w_base_z"},
                     {}},
       endEffectorErrorCaption, endEffectorErrorFigure},
  };
  return table;
}

const RunFigureRow& runFigureRow(RunFigure which) {
  for (const RunFigureRow& row : runFigureTable())
    if (row.which == which) return row;
  throw std::invalid_argument("unknown run figure");
}

std::vector<RunFigure> allRunFigures() {
  std::vector<RunFigure> out;
  for (const RunFigureRow& row : runFigureTable()) out.push_back(row.which);
  return out;
}

std::string figureStem(RunFigure which) {
  return runFigureRow(which).stem;
}

std::string figureCaption(RunFigure which, const RunInfo& info) {
  return runFigureRow(which).caption(info);
}

graphics::plot::Figure runFigure(RunFigure which, const sim::Trace& trace, const RunInfo& info) {
  return runFigureRow(which).draw(which, trace, info);
}

}  // namespace spacearm::report
