// The resolved scenario as tables: the same values `spacearm show` writes, laid out to be read.
#include "report/sections/ScenarioSection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <type_traits>
#include <variant>

#include "base/JoinedText.h"
#include "base/SignificantDigits.h"
#include "model/DemParameters.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "sim/Trace.h"

namespace spacearm::report {

namespace {

// Exact values, as in the scenario file: the page says what was simulated, not a rounding of it.
std::string num(double x) {
  return sim::formatNumber(x);
}

// A body's vector or tensor entry: ten significant digits, every digit a scenario file or a URDF
// gives in practice; past them, and below 1e-12 of the largest entry beside it, is the round-off
// of a URDF's frame changes (0.09999999999999998 for 0.1, an off-diagonal -2.9e-16 beside 1.35).
// The resolved scenario.toml the page links keeps every digit.
std::string entry(double x, double largest) {
  if (std::abs(x) <= 1e-12 * largest) x = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string vec3(const Eigen::Vector3d& v) {
  const double largest = v.cwiseAbs().maxCoeff();
  return "(" + entry(v.x(), largest) + ", " + entry(v.y(), largest) + ", " + entry(v.z(), largest) +
         ")";
}

// The six distinct entries of a symmetric tensor, in the scenario file's order.
std::string tensor(const Eigen::Matrix3d& I) {
  const double m = I.cwiseAbs().maxCoeff();
  return "(" + entry(I(0, 0), m) + ", " + entry(I(1, 1), m) + ", " + entry(I(2, 2), m) + ", " +
         entry(I(0, 1), m) + ", " + entry(I(0, 2), m) + ", " + entry(I(1, 2), m) + ")";
}

template <class Container>
std::string list(const Container& values) {
  return "(" + base::joined(values, ", ", [](double v) { return num(v); }) + ")";
}

using Rows = std::vector<TableRowView>;

TableView table(const std::string& title, std::vector<std::string> headers, Rows rows) {
  return {title, std::move(headers), std::move(rows)};
}

TableRowView row(std::vector<std::string> cells) {
  return {std::move(cells), std::nullopt};
}

// Rows of (setting, value, unit).
struct Settings {
  Rows rows;
  void add(const std::string& name, const std::string& value, const std::string& unit = "") {
    rows.push_back(row({name, value, unit}));
  }
  TableView as(const std::string& title) {
    return table(title, {"Setting", "Value", "Unit"}, std::move(rows));
  }
};

bool lists(const scenario::Scenario& sc, control::ControllerKind controller) {
  return std::find(sc.controllers.begin(), sc.controllers.end(), controller) !=
         sc.controllers.end();
}

TableView runTable(const scenario::Scenario& sc) {
  Settings s;
  s.add("plant", plant::toString(sc.plant));
  s.add("controllers", control::joinedNames(sc.controllers));
  s.add("duration", num(sc.run.duration), "s");
  s.add("output interval", num(sc.run.output_interval), "s");
  const sim::IntegratorSettings& is = sc.run.integrator;
  s.add("integrator", sim::toString(is.method));
  s.add("accuracy", num(is.accuracy), "relative");
  s.add("constraint tolerance", num(is.constraint_tolerance));
  s.add("max step", is.max_step > 0 ? num(is.max_step) : "no limit", is.max_step > 0 ? "s" : "");
  s.add("max steps", std::to_string(is.max_steps));
  s.add("output rows", is.interpolate_output ? "interpolated between steps" : "landed on");
  const plant::InitialConditions& ic = sc.initial;
  const int n = sc.system.armLinkCount();
  std::vector<double> q(n, 0.0), dq(n, 0.0);
  for (int k = 0; k < n && k < ic.q.size(); ++k) q[k] = ic.q[k];
  for (int k = 0; k < n && k < ic.dq.size(); ++k) dq[k] = ic.dq[k];
  s.add("initial q (joint 2 first)", list(q), "rad");
  s.add("initial dq", list(dq), "rad/s");
  const Eigen::Quaterniond& a = ic.base_attitude;
  s.add("initial base attitude (w, x, y, z)",
        list(std::vector<double>{a.w(), a.x(), a.y(), a.z()}));
  s.add("initial base angular velocity", vec3(ic.base_angular_velocity), "rad/s");
  if (!lists(sc, control::ControllerKind::OpenLoop) || sc.controllers.size() > 1)
    s.add("control", sc.sample_rate ? "sampled, zero-order hold" : "continuous");
  if (sc.sample_rate) s.add("sample rate", num(*sc.sample_rate), "Hz");
  return s.as("Run");
}

// "[4, 12], [4, 12], ...": each joint's gain range, joint 2 first.
std::string rangeList(const std::vector<control::GainRanges>& r, bool kp) {
  return base::joined(r, ", ", [kp](const control::GainRanges& g) {
    return "[" + num(kp ? g.KP_min : g.KD_min) + ", " + num(kp ? g.KP_max : g.KD_max) + "]";
  });
}

// "3135, 3.994e+04, ...": per-joint values to 4 significant digits (gain_scale's are products).
std::string shortList(const std::vector<double>& v) {
  return base::joined(v, ", ", [](double x) { return base::significantDigits(x, 4); });
}

// The per-joint values a law was given (or gain_scale chose), beside the scalar rows they replace.
void addPerJointControl(const control::ControllerSettings& c, Settings& s, bool sliding_mode,
                        const std::function<bool(control::ControlTable)>& reads) {
  const std::string each = " per joint (joint 2 first)";
  if (sliding_mode) {
    if (!c.sliding_mode.joint_k1.empty()) s.add("k1" + each, shortList(c.sliding_mode.joint_k1));
    if (!c.sliding_mode.joint_k2.empty())
      s.add("k2" + each, shortList(c.sliding_mode.joint_k2), "N m");
    if (!c.sliding_mode.joint_delta.empty())
      s.add("delta" + each, shortList(c.sliding_mode.joint_delta), "rad/s");
  }
  if (reads(control::ControlTable::GainRanges) && !c.fuzzy.joint_ranges.empty()) {
    s.add("K_P range" + each, rangeList(c.fuzzy.joint_ranges, true), "1/s");
    s.add("K_D range" + each, rangeList(c.fuzzy.joint_ranges, false));
  }
  const auto fixed = [&](const std::string& law, const control::FixedGainParameters& g) {
    if (!g.joint_normalized.empty())
      s.add(law + ": K'_p, K'_d, alpha" + each,
            base::joined(g.joint_normalized, "; ", [](const control::NormalizedGains& n) {
              return num(n.KPN) + ", " + num(n.KDN) + ", " + num(n.alpha);
            }));
    if (!g.joint_ranges.empty()) {
      s.add(law + ": K_P range" + each, rangeList(g.joint_ranges, true));
      s.add(law + ": K_D range" + each, rangeList(g.joint_ranges, false));
    }
    if (!g.joint_scale.empty()) s.add(law + ": gain scale" + each, shortList(g.joint_scale));
  };
  if (reads(control::ControlTable::Smpid)) fixed("smpid", c.smpid);
  if (reads(control::ControlTable::Pid)) fixed("pid", c.pid.gains);
  if (reads(control::ControlTable::Ctc) && !c.ctc.joint_omega.empty())
    s.add("ctc: omega" + each, shortList(c.ctc.joint_omega), "rad/s");
}

TableView controlTable(const scenario::Scenario& sc) {
  const control::ControllerSettings& c = sc.control;
  Settings s;
  const std::vector<control::ControllerKind> laws =
      control::lawsEvaluated(sc.controllers, c.rmrc_joint_law);
  const auto reads = [&](control::ControlTable t) { return control::anyReads(laws, t); };
  const bool fuzzy = reads(control::ControlTable::Fuzzy);
  const bool sliding_mode = std::any_of(laws.begin(), laws.end(), [](control::ControllerKind k) {
    return control::traitsOf(k).sliding_surface;
  });
  // ctc, the default, is left unsaid so that the pages of ctc runs keep their bytes.
  if (reads(control::ControlTable::GjmRmrc) && c.rmrc_joint_law != control::ControllerKind::Ctc)
    s.add("gjm-rmrc: joint law", control::nameOf(c.rmrc_joint_law));
  if (sliding_mode) {
    s.add("k1 (sliding mode)", num(c.sliding_mode.k1));
    s.add("k2 (sliding mode)", num(c.sliding_mode.k2), "N m");
    s.add("delta, boundary layer", num(c.sliding_mode.delta), "rad/s");
    s.add("robust term",
          c.sliding_mode.robust_term == control::RobustTerm::Saturation ? "sat" : "sgn");
  }
  if (reads(control::ControlTable::GainRanges)) {
    const control::GainRanges& r = c.fuzzy.ranges;
    s.add("K_P range", "[" + num(r.KP_min) + ", " + num(r.KP_max) + "]", "1/s");
    s.add("K_D range", "[" + num(r.KD_min) + ", " + num(r.KD_max) + "]");
  }
  if (fuzzy) {
    const control::FuzzySchedulerParameters& f = c.fuzzy;
    s.add("fuzzy: clamp inputs to universe", f.clamp_to_universe ? "yes" : "no");
    s.add("fuzzy: Small, Big output centres", num(f.small) + ", " + num(f.big));
    s.add("fuzzy: alpha levels", list(f.alpha_levels));
    s.add("fuzzy: error term centres", list(f.error.centres), "rad");
    s.add("fuzzy: error sigma, universe",
          num(f.error.sigma) + ", [" + num(f.error.universe_min) + ", " +
              num(f.error.universe_max) + "]",
          "rad");
    s.add("fuzzy: error-rate term centres", list(f.error_rate.centres), "rad/s");
    s.add("fuzzy: error-rate sigma, universe",
          num(f.error_rate.sigma) + ", [" + num(f.error_rate.universe_min) + ", " +
              num(f.error_rate.universe_max) + "]",
          "rad/s");
  }
  auto fixed = [&](const std::string& law, const control::FixedGainParameters& g) {
    s.add(law + ": K'_p, K'_d, alpha",
          num(g.normalized.KPN) + ", " + num(g.normalized.KDN) + ", " + num(g.normalized.alpha));
  };
  if (reads(control::ControlTable::Smpid)) fixed("smpid", c.smpid);
  if (reads(control::ControlTable::Pid)) fixed("pid", c.pid.gains);
  if (reads(control::ControlTable::Ctc))
    s.add("ctc: omega, triple pole", num(c.ctc.omega), "rad/s");
  if (reads(control::ControlTable::Literal))
    s.add("fsmpid-literal: lambda1, lambda2, lambda3, robust sign",
          num(c.literal.lambda1) + ", " + num(c.literal.lambda2) + ", " + num(c.literal.lambda3) +
              ", " + num(c.literal.robust_sign));
  addPerJointControl(c, s, sliding_mode, reads);
  return s.as("Control constants");
}

TableView referencesTable(const scenario::Scenario& sc) {
  Rows rows;
  for (std::size_t k = 0; k < sc.references.size(); ++k)
    std::visit(
        [&](const auto& r) {
          using T = std::decay_t<decltype(r)>;
          const std::string joint = model::jointCell(sc.system, static_cast<int>(k));
          const bool held = k < sc.reference_origins.size() &&
                            sc.reference_origins[k] == scenario::ReferenceOrigin::Held;
          if constexpr (std::is_same_v<T, control::StepReference>) {
            if (held)
              rows.push_back(row({joint, "hold",
                                  num(r.value) + " rad, its angle at the start (no [[reference]] "
                                                 "names it)"}));
            else
              rows.push_back(row({joint, "step",
                                  "from " + num(r.initial) + " rad to " + num(r.value) +
                                      " rad at " + num(r.time) + " s"}));
          } else if constexpr (std::is_same_v<T, control::PulseReference>)
            rows.push_back(row(
                {joint, "pulse",
                 num(r.amplitude) + " rad from " + num(r.start) + " s to " + num(r.end) + " s"}));
          else if constexpr (std::is_same_v<T, control::SinusoidReference>)
            rows.push_back(row({joint, "sinusoid",
                                num(r.offset) + " + " + num(r.amplitude) + " sin(" + num(r.omega) +
                                    " t + " + num(r.phase) + ") rad"}));
          else if constexpr (std::is_same_v<T, control::QuinticReference>)
            rows.push_back(
                row({joint, "quintic",
                     "from " + num(r.initial) + " rad to " + num(r.value) + " rad, at rest, over " +
                         num(r.start) + " s to " + num(r.end) + " s"}));
          else if constexpr (std::is_same_v<T, control::TrapezoidReference>)
            rows.push_back(
                row({joint, "trapezoid",
                     "from " + num(r.initial) + " rad to " + num(r.value) + " rad from " +
                         num(r.start) + " s, rate up to " + num(r.max_rate) +
                         " rad/s, acceleration up to " + num(r.max_acceleration) + " rad/s^2"}));
          else if constexpr (std::is_same_v<T, control::SplineReference>) {
            std::vector<std::string> points;
            for (const auto& p : r.points)
              points.push_back(num(p.value) + " rad at " + num(p.time) + " s");
            rows.push_back(
                row({joint, "spline (at rest at both ends)", base::joined(points, ", ")}));
          } else {
            std::vector<std::string> holds = {num(r.initial) + " rad"};
            for (const auto& h : r.holds)
              holds.push_back(num(h.value) + " rad from " + num(h.time) + " s");
            rows.push_back(row({joint, "piecewise constant", base::joined(holds, ", ")}));
          }
        },
        sc.references[k].shape());
  return table("References", {"Joint", "Kind", "Desired angle"}, std::move(rows));
}

// A step on from its start to the end of the run: the only kind the paper's cases have.
bool plainStep(const sim::DisturbanceTimeLaw& law) {
  return law.kind == sim::DisturbanceTimeLaw::Kind::Step && !std::isfinite(law.end);
}

// "step", or "sin(w (t - t0) + phase)" with its numbers.
std::string lawText(const sim::DisturbanceTimeLaw& law) {
  if (law.kind == sim::DisturbanceTimeLaw::Kind::Step) return "step";
  return "sin(" + num(law.angular_frequency) + " (t \u2212 " + num(law.start) + ") + " +
         num(law.phase) + ")";
}

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

TableView disturbancesTable(const scenario::Scenario& sc) {
  const sim::Disturbances& ds = sc.disturbances;
  Rows rows;
  bool plain = ds.wrenches.empty();
  for (const auto& joint : ds.joints)
    for (const auto& d : joint) plain = plain && plainStep(d.law);
  if (plain) {
    for (std::size_t k = 0; k < ds.joints.size(); ++k)
      for (const auto& d : ds.joints[k])
        rows.push_back(row(
            {model::jointCell(sc.system, static_cast<int>(k)), num(d.law.start), num(d.value)}));
    return table("Disturbances (torque steps on the plant)", {"Joint", "From (s)", "Torque (N m)"},
                 std::move(rows));
  }
  const auto until = [](const sim::DisturbanceTimeLaw& law) {
    return std::isfinite(law.end) ? num(law.end) : std::string("the end");
  };
  for (std::size_t k = 0; k < ds.joints.size(); ++k)
    for (const auto& d : ds.joints[k])
      rows.push_back(row({"joint " + model::jointCell(sc.system, static_cast<int>(k)),
                          lawText(d.law), num(d.law.start), until(d.law), num(d.value) + " N m"}));
  for (const auto& w : ds.wrenches)
    rows.push_back(row({w.wrench.body == plant::WrenchBody::Base ? "base" : "end effector",
                        lawText(w.law), num(w.law.start), until(w.law),
                        "force " + vectorText(w.wrench.force) + " N, torque " +
                            vectorText(w.wrench.torque) + " N m (inertial frame)"}));
  return table("Disturbances on the plant (t in s)",
               {"On", "Law", "From (s)", "Until (s)", "Value"}, std::move(rows));
}

TableView torquesTable(const scenario::Scenario& sc) {
  Rows rows;
  for (std::size_t k = 0; k < sc.torques.size(); ++k) {
    const sim::TorqueProfile& p = sc.torques[k];
    const std::string steps = base::joined(
        p.steps, ", ", [](const auto& s) { return num(s.value) + " from " + num(s.start) + " s"; });
    const std::string sines = base::joined(p.sinusoids, ", ", [](const auto& s) {
      return num(s.amplitude) + " sin(" + num(s.angular_frequency) + " t + " + num(s.phase) + ")";
    });
    rows.push_back(
        row({model::jointCell(sc.system, static_cast<int>(k)), num(p.constant), steps, sines}));
  }
  return table("Prescribed torques (N m; t in s)", {"Joint", "Constant", "Steps", "Sinusoids"},
               std::move(rows));
}

}  // namespace

TableView bodiesTable(const std::string& title, const model::ManipulatorParameters& p) {
  Rows rows;
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const model::BodyParameters& b = p.bodies[i];
    const std::string body = i == 0 ? (b.name.empty() ? "1 (base)" : "1 (base: " + b.name + ")")
                             : b.name.empty() ? std::to_string(i + 1)
                                              : std::to_string(i + 1) + " (" + b.name + ")";
    rows.push_back(
        row({body, entry(b.mass, 0), tensor(b.inertia), i == 0 ? std::string() : vec3(b.L),
             vec3(b.R), i == 0 ? std::string() : vec3(p.joint_axes[i - 1])}));
  }
  return table(
      title,
      {"Body", "m (kg)", "I: xx, yy, zz, xy, xz, yz (kg m\u00b2)", "L (m)", "R (m)", "joint axis"},
      std::move(rows));
}

TableView demTable(const std::string& title, const model::ManipulatorParameters& p) {
  const model::DemParameters dem = model::mapToDem(p);
  Rows rows;
  for (std::size_t i = 0; i < dem.links.size(); ++i) {
    const model::DemLink& l = dem.links[i];
    rows.push_back(row({std::to_string(i + 1) + "\u2032", vec3(l.W), vec3(l.lc), entry(l.mass, 0),
                        tensor(l.inertia)}));
  }
  return table(title,
               {"Link", "W (m)", "l\u1d9c (m)", "m\u2032 (kg)",
                "I\u2032: xx, yy, zz, xy, xz, yz (kg m\u00b2)"},
               std::move(rows));
}

ScenarioSectionView scenarioSection(const scenario::Scenario& sc, const std::string& toml_link) {
  std::vector<TableView> tables;
  tables.push_back(runTable(sc));
  tables.push_back(bodiesTable("Bodies of the " + plant::toString(sc.plant) + " plant", sc.system));
  tables.push_back(demTable("Its DEM, by Eq. (11)", sc.system));
  const bool open_loop = lists(sc, control::ControllerKind::OpenLoop);
  if (open_loop) tables.push_back(torquesTable(sc));
  if (sc.controllers.size() > (open_loop ? 1u : 0u)) {
    tables.push_back(controlTable(sc));
    tables.push_back(referencesTable(sc));
    // Only a case with a disturbance gets the table (the list holds one entry per joint).
    if (!sc.disturbances.empty()) tables.push_back(disturbancesTable(sc));
    tables.push_back(sc.estimate
                         ? bodiesTable("The controller's estimate of the bodies", *sc.estimate)
                         : table("The controller's estimate of the bodies", {"Estimate"},
                                 Rows{row({"the plant's own bodies (exact model)"})}));
  }
  const int n = sc.system.armLinkCount();
  const std::string controllers = control::joinedNames(sc.controllers);
  const std::string summary =
      plant::toString(sc.plant) + " plant, " + std::to_string(n) + " active joint" +
      (n == 1 ? "" : "s") + ", " + num(sc.run.duration) + " s, " +
      (open_loop && sc.controllers.size() == 1 ? std::string("prescribed torques")
                                               : "controllers " + controllers);
  return {toml_link, summary, std::move(tables)};
}

}  // namespace spacearm::report
