// The pieces the run figures share.
#include "report/figures/FigureParts.h"

#include <cmath>

#include "graphics/plot/TextFormat.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {

using graphics::plot::Dash;
using graphics::plot::Figure;
using graphics::plot::Panel;

std::string jointColumn(const std::string& stem, int joint) {
  return stem + std::to_string(joint);
}

std::string runSuffix(const RunInfo& info) {
  std::string s = info.case_name;
  if (!info.controller.empty()) s += (s.empty() ? "" : ", ") + info.controller;
  return s.empty() ? std::string() : " \u2014 " + s;
}

std::string sub(int joint) {
  return graphics::plot::subscript(joint);
}

std::string jointPanelTitle(int joint, const std::vector<std::string>& joint_names) {
  const std::string tail = jointNameTail(joint, joint_names);
  return "joint " + std::to_string(joint) + (tail.empty() ? "" : " (" + tail.substr(1) + ")");
}

std::string jointNameTail(int joint, const std::vector<std::string>& joint_names) {
  const int k = joint - 2;
  if (k < 0 || static_cast<std::size_t>(k) >= joint_names.size()) return "";
  const std::string& name = joint_names[static_cast<std::size_t>(k)];
  return name.empty() ? "" : " " + name;
}

std::string timeLabel() {
  return graphics::plot::axisLabel("time", "t", "s");
}

std::string number(double v) {
  return graphics::plot::withUnicodeMinus(sim::formatNumber(v));
}

double jointPanelHeight(std::size_t joints) {
  return joints <= 2 ? 200.0 : 170.0;
}

void addEventMarkers(Panel& p, const RunInfo& info, const std::vector<double>& t, bool labels) {
  if (t.empty()) return;
  const double t0 = t.front(), t1 = t.back();
  for (double te : info.reference_edges)
    if (std::isfinite(te) && te > t0 && te <= t1)
      p.markers.push_back(
          {te, labels ? "reference edge" : "", graphics::plot::ink::frame, Dash::Dashed});
  if (info.disturbance_onset && *info.disturbance_onset > t0 && *info.disturbance_onset <= t1)
    p.markers.push_back(
        {*info.disturbance_onset, labels ? "disturbance on" : "", kOnsetColor, Dash::DashDot});
}

Figure jointFigure(const std::string& title, const std::vector<int>& joints,
                   const std::vector<std::string>& joint_names) {
  Figure f;
  f.title = title;
  f.width = kHalfSlot;
  f.share_x = true;
  for (int j : joints) {
    Panel p;
    p.title = jointPanelTitle(j, joint_names);
    p.height = jointPanelHeight(joints.size());
    f.panels.push_back(std::move(p));
  }
  return f;
}

void finishTimeFigure(Figure& f) {
  if (!f.panels.empty()) f.panels.back().x.label = timeLabel();
}

}  // namespace spacearm::report
