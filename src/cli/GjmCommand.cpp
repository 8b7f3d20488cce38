// `spacearm gjm`: the generalized Jacobian J* of a run's pose, its singular values and condition.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/RunSource.h"
#include "cli/ScenarioSource.h"
#include "graphics/render/Filmstrip.h"
#include "model/GeneralizedJacobian.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "sim/Trace.h"

namespace spacearm::cli {

namespace {

struct GjmOptions {
  std::string source, embedded_case, controller;
  double time = 0;
  double max_wall = kDefaultMaxWall;
  bool json = false, along = false;
};

// The pose J* is taken at: where it came from, and the state's joint and momentum values.
struct Pose {
  scenario::Scenario scenario;
  std::string from;  // "initial state", or "<controller> run, row R"
  double t = 0;
  Eigen::VectorXd q, dq;
  Eigen::Quaterniond base_attitude = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_GC = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();  // C0, L about C0
};

Pose initialPose(scenario::Scenario sc) {
  Pose pose;
  const int n = sc.system.armLinkCount();
  const auto& ic = sc.initial;
  pose.q = ic.q.size() == 0 ? Eigen::VectorXd::Zero(n) : ic.q;
  pose.dq = ic.dq.size() == 0 ? Eigen::VectorXd::Zero(n) : ic.dq;
  pose.base_attitude = ic.base_attitude.normalized();
  pose.from = "initial state";
  pose.scenario = std::move(sc);
  return pose;  // L: from the base rate given, once the pose's J* is known (initialMomentum)
}

// The initial state's angular momentum about C0: the plant sets the base's linear velocity for
// zero linear momentum, P = M v_0 + H_b,vw w_0 + H_bm,v dq = 0 (H_b's top left block is M E);
// L about C_1 is then H_b's and H_bm's lower rows times the speeds, and equally about C0.
Eigen::Vector3d initialMomentum(const model::GeneralizedJacobian& g, const Pose& pose) {
  const Eigen::Vector3d w_0 = pose.scenario.initial.base_angular_velocity;
  const Eigen::Vector3d v_0 =
      -(g.H_b.topRightCorner<3, 3>() * w_0 + g.H_bm.topRows<3>() * pose.dq) / g.H_b(0, 0);
  return g.H_b.bottomLeftCorner<3, 3>() * v_0 + g.H_b.bottomRightCorner<3, 3>() * w_0 +
         g.H_bm.bottomRows<3>() * pose.dq;
}

// The recorded row nearest `time`, as `frame` picks it (no state is interpolated).
std::size_t rowNear(const SourcedRun& run, double time) {
  const std::vector<double>& t = run.trace.column("t");
  if (t.empty() || !(time >= t.front() && time <= t.back()))
    throw std::runtime_error(
        "--time " + sim::formatNumber(time) + " is outside the run (" +
        (t.empty() ? "no rows"
                   : sim::formatNumber(t.front()) + " to " + sim::formatNumber(t.back()) + " s") +
        ")");
  return graphics::render::nearestSamples(t, {time}).front();
}

Pose recordedPose(const SourcedRun& run, std::size_t row) {
  const sim::Trace& tr = run.trace;
  const std::vector<double>& t = tr.column("t");
  const int n = run.scenario.system.armLinkCount();
  Pose pose;
  pose.scenario = run.scenario;
  pose.from = run.controller + " run, row " + std::to_string(row);
  pose.t = t[row];
  pose.q.resize(n);
  pose.dq.resize(n);
  for (int k = 0; k < n; ++k) {
    pose.q(k) = tr.column("q" + model::jointLabel(k))[row];
    pose.dq(k) = tr.column("dq" + model::jointLabel(k))[row];
  }
  auto at = [&](const char* c) { return tr.column(c)[row]; };
  pose.base_attitude =
      Eigen::Quaterniond(at("base_qw"), at("base_qx"), at("base_qy"), at("base_qz")).normalized();
  pose.p_GC = Eigen::Vector3d(at("com_x"), at("com_y"), at("com_z"));
  pose.L = Eigen::Vector3d(at("L_x"), at("L_y"), at("L_z"));
  return pose;
}

// J* at the pose, with the base placed so that the system's centre of mass is where it was.
model::GeneralizedJacobian gjmAt(const Pose& pose) {
  const model::ManipulatorParameters& p = pose.scenario.system;
  model::GeneralizedJacobian g(p);
  const Eigen::Matrix3d R = pose.base_attitude.toRotationMatrix();
  computeGeneralizedJacobian(p, R, Eigen::Vector3d::Zero(), pose.q, g);
  computeGeneralizedJacobian(p, R, pose.p_GC - g.p_GC, pose.q, g);
  return g;
}

nlohmann::json conditioningJson(const model::JacobianConditioning& c) {
  std::vector<double> s(c.singular_values.data(),
                        c.singular_values.data() + c.singular_values.size());
  return {{"singular_values", s},
          {"condition_number", std::isinf(c.condition_number) ? nlohmann::json(nullptr)
                                                              : nlohmann::json(c.condition_number)},
          {"manipulability", c.manipulability}};
}

int printJson(const Pose& pose, const model::GeneralizedJacobian& g) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    std::vector<double> row(g.n());
    for (int c = 0; c < g.n(); ++c) row[c] = g.J_star(r, c);
    rows.push_back(row);
  }
  const Eigen::Matrix<double, 6, 1> v =
      model::endEffectorVelocity(g, pose.dq, Eigen::Vector3d::Zero(), pose.L);
  nlohmann::json out = {
      {"scenario", pose.scenario.name},
      {"from", pose.from},
      {"t", pose.t},
      {"q", std::vector<double>(pose.q.data(), pose.q.data() + pose.q.size())},
      {"end_effector", {g.p_E.x(), g.p_E.y(), g.p_E.z()}},
      {"J_star", rows},
      {"conditioning", conditioningJson(model::conditioning(g.J_star))},
      {"translational_conditioning", conditioningJson(model::conditioning(g.J_star.topRows(3)))},
      {"angular_momentum", {pose.L.x(), pose.L.y(), pose.L.z()}},
      {"end_effector_velocity", {v(0), v(1), v(2), v(3), v(4), v(5)}}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

void printConditioning(const char* what, const model::JacobianConditioning& c) {
  std::printf("%s\n  singular values:", what);
  for (int k = 0; k < c.singular_values.size(); ++k) std::printf(" %.6g", c.singular_values(k));
  if (std::isinf(c.condition_number))
    std::printf("\n  condition number: inf (singular)\n");
  else
    std::printf("\n  condition number: %.6g\n", c.condition_number);
  std::printf("  manipulability:   %.6g\n", c.manipulability);
}

int printTable(const Pose& pose, const model::GeneralizedJacobian& g) {
  const model::ManipulatorParameters& p = pose.scenario.system;
  std::printf("GJM of %s at t = %s s (%s)\n", pose.scenario.name.c_str(),
              sim::formatNumber(pose.t).c_str(), pose.from.c_str());
  std::printf("  base attitude (w x y z): %.6f %.6f %.6f %.6f\n", pose.base_attitude.w(),
              pose.base_attitude.x(), pose.base_attitude.y(), pose.base_attitude.z());
  std::printf("  end effector (m, in G, C0 at the origin of the run): %.6f %.6f %.6f\n", g.p_E.x(),
              g.p_E.y(), g.p_E.z());
  std::printf("\nJ* = J_m - J_b H_b^-1 H_bm, [v_E; w_E] = J* dq at zero momentum\n");
  std::printf("  %-28s %10s", "joint", "q (rad)");
  for (const char* row : {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"}) std::printf(" %11s", row);
  std::printf("\n");
  for (int k = 0; k < g.n(); ++k) {  // one joint's column of J* a line
    std::printf("  %-28s %10.6f", model::jointCell(p, k).c_str(), pose.q(k));
    for (int r = 0; r < 6; ++r) std::printf(" %11.6f", g.J_star(r, k));
    std::printf("\n");
  }
  std::printf(
      "  (each line is one column of J*: v_E in m/s and w_E in rad/s per rad/s of the joint)\n\n");
  printConditioning("J* (6 x n; m/s and rad/s mixed: the numbers depend on the units)",
                    model::conditioning(g.J_star));
  printConditioning("its rows of v_E alone (3 x n)", model::conditioning(g.J_star.topRows(3)));
  const Eigen::Matrix<double, 6, 1> zero = g.J_star * pose.dq;
  const Eigen::Matrix<double, 6, 1> drift =
      model::endEffectorVelocity(g, pose.dq, Eigen::Vector3d::Zero(), pose.L) - zero;
  std::printf(
      "\nAt the joint rates here: J* dq = v_E %.6g %.6g %.6g m/s, w_E %.6g %.6g %.6g rad/s\n",
      zero(0), zero(1), zero(2), zero(3), zero(4), zero(5));
  std::printf(
      "The angular momentum about C0 here, |L| = %.3g N m s, adds J_b H_b^-1 h: "
      "|v| %.3g m/s, |w| %.3g rad/s\n",
      pose.L.norm(), drift.head<3>().norm(), drift.tail<3>().norm());
  return 0;
}

// `--along`: J*'s conditioning at every recorded row of the run, as CSV on stdout.
int printAlong(const SourcedRun& run) {
  const std::size_t rows = run.trace.rowCount();
  const int m = std::min(6, run.scenario.system.armLinkCount());
  std::string out = "t";
  for (int k = 1; k <= m; ++k) out += ",sigma" + std::to_string(k);
  out += ",condition,manipulability,condition_v,manipulability_v\n";
  for (std::size_t row = 0; row < rows; ++row) {
    const Pose pose = recordedPose(run, row);
    const model::GeneralizedJacobian g = gjmAt(pose);
    const model::JacobianConditioning c = model::conditioning(g.J_star);
    const model::JacobianConditioning cv = model::conditioning(g.J_star.topRows(3));
    out += sim::formatNumber(pose.t);
    for (int k = 0; k < m; ++k) out += "," + sim::formatNumber(c.singular_values(k));
    for (double x : {c.condition_number, c.manipulability, cv.condition_number, cv.manipulability})
      out += "," + sim::formatNumber(x);
    out += "\n";
  }
  std::cout << out;
  return 0;
}

// The run a time past 0 (or --along) needs: read from its folder, or simulated here.
SourcedRun theRun(const GjmOptions& o, scenario::Scenario sc) {
  if (!o.along && o.time > sc.run.duration)  // refused before the run, not after it
    throw std::runtime_error("--time " + sim::formatNumber(o.time) + " is outside the run (0 to " +
                             sim::formatNumber(sc.run.duration) + " s)");
  SourcedRun run = runScenario(std::move(sc), o.controller, o.max_wall);
  if (!run.ok)
    std::cerr << "spacearm: gjm: " << run.scenario.name << " / " << run.controller << " failed ("
              << run.failure << "): its recorded rows are read\n";
  return run;
}

int printGjm(const GjmOptions& o) {
  const bool folder = !o.source.empty() && std::filesystem::is_directory(o.source);
  Pose pose;
  if (folder || o.along || o.time != 0) {
    const SourcedRun run = folder
                               ? sourceRun(o.source, o.controller, o.max_wall)
                               : theRun(o, o.source.empty() ? resolveScenario("", o.embedded_case)
                                                            : sourceScenario(o.source));
    if (o.along) return printAlong(run);
    pose = recordedPose(run, rowNear(run, o.time));
  } else {
    pose = initialPose(o.source.empty() ? resolveScenario("", o.embedded_case)
                                        : sourceScenario(o.source));
  }
  const model::GeneralizedJacobian g = gjmAt(pose);
  if (pose.from == "initial state") pose.L = initialMomentum(g, pose);
  return o.json ? printJson(pose, g) : printTable(pose, g);
}

}  // namespace

Action addGjmCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "gjm",
      "Print the generalized Jacobian J* (Umetani and Yoshida 1989) of the free-floating arm at a "
      "run's pose, with its singular values and condition number");
  auto o = std::make_shared<GjmOptions>();
  auto* source = cmd->add_option("source", o->source,
                                 "Scenario file, embedded case name, run folder or case folder "
                                 "(as `frame`; default: Table 4)");
  cmd->add_option("--case", o->embedded_case, "Embedded case by name")->excludes(source);
  cmd->add_option("--time", o->time,
                  "Time in s (default 0: the initial state, not simulated); else the run's "
                  "recorded row nearest it, not interpolated")
      ->check(CLI::Range(0.0, 1e5));
  cmd->add_option("--controller", o->controller,
                  "The run's law (default: fsmpid when the scenario lists it, else its first)");
  auto* json = cmd->add_flag("--json", o->json, "Print J*, its conditioning and the pose as JSON");
  cmd->add_flag("--along", o->along,
                "Print J*'s singular values, condition number and manipulability (and of its "
                "rows of v_E alone: condition_v, manipulability_v) at every recorded row of the "
                "run, as CSV")
      ->excludes(json);
  addMaxWallOption(*cmd, o->max_wall);
  addQuietOption(*cmd);
  return [o] { return printGjm(*o); };
}

}  // namespace spacearm::cli
