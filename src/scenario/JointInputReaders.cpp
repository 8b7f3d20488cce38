// The inputs per active joint: prescribed torques ([[torque]]) and references ([[reference]]).
#include "scenario/JointInputReaders.h"

#include <cmath>
#include <optional>

#include "model/JointNames.h"
#include "scenario/ScenarioLimits.h"

namespace spacearm::scenario {

namespace {

sim::TorqueProfile readTorque(const LocatedTable& t) {
  t.allowOnly({"joint", "constant", "steps", "sinusoids"});
  sim::TorqueProfile p;
  p.constant = t.number("constant", 0, kAnyTorque);
  for (const LocatedTable& s : t.tables("steps")) {
    s.allowOnly({"value", "start"});
    p.steps.push_back({s.number("value", 0, kAnyTorque), s.number("start", 0, kTime)});
  }
  for (const LocatedTable& s : t.tables("sinusoids")) {
    s.allowOnly({"amplitude", "angular_frequency", "phase"});
    p.sinusoids.push_back({s.number("amplitude", 0, kAnyTorque),
                           s.number("angular_frequency", 1, closed(0, kMaxFrequency, "rad/s")),
                           s.number("phase", 0, kAnyAngle)});
  }
  return p;
}

// A number the table must give (no default), in `range`.
double required(const LocatedTable& t, const std::string& key, const NumberRange& range,
                const std::string& what) {
  if (!t.has(key)) t.fail(t.where(), t.qualified(key), "needs `" + key + "`: " + what);
  return t.number(key, 0, range);
}

control::SplineReference readSpline(const LocatedTable& t) {
  if (!t.has("points"))
    t.fail(t.where(), t.qualified("points"),
           "needs `points = [[t, q], ...]`: times (s) increasing, angles (rad)");
  control::SplineReference r;
  const auto rows = t.numberRows("points", {kTime, kAnyAngle});
  if (rows.size() < 2)
    t.fail("points", "needs at least two points (got " + std::to_string(rows.size()) + ")");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && !(rows[i][0] > rows[i - 1][0]))
      t.fail(t.node("points")->as_array()->get(i)->source(),
             t.qualified("points") + "[" + std::to_string(i) + "]",
             "its time must be after the previous point's (" + shortText(rows[i - 1][0]) + " s)");
    r.points.push_back({rows[i][0], rows[i][1]});
  }
  return r;
}

// The rest-to-rest kinds (quintic, trapezoid, spline); nullopt for another kind. A quintic's and
// a trapezoid's `initial` default to q0, as a step's does.
std::optional<control::Reference> readRestToRest(const LocatedTable& t, const std::string& kind,
                                                 double q0) {
  if (kind == "quintic") {
    t.allowOnly({"joint", "kind", "initial", "value", "start", "end"});
    control::QuinticReference r;
    r.initial = t.number("initial", q0, kAnyAngle);
    r.value = required(t, "value", kAnyAngle, "the angle to reach (rad)");
    r.start = t.number("start", 0, kTime);
    r.end = required(t, "end", kTime, "when the angle is reached (s)");
    if (!(r.end > r.start)) t.fail("end", "must be after start (" + shortText(r.start) + " s)");
    return control::Reference(r);
  }
  if (kind == "trapezoid") {
    t.allowOnly({"joint", "kind", "initial", "value", "start", "max_rate", "max_acceleration"});
    control::TrapezoidReference r;
    r.initial = t.number("initial", q0, kAnyAngle);
    r.value = required(t, "value", kAnyAngle, "the angle to reach (rad)");
    r.start = t.number("start", 0, kTime);
    r.max_rate = required(t, "max_rate", positiveUpTo(kMaxRate, "rad/s"), "the rate limit");
    r.max_acceleration = required(t, "max_acceleration", positiveUpTo(kMaxAcceleration, "rad/s^2"),
                                  "the acceleration limit");
    return control::Reference(r);
  }
  if (kind == "spline") {
    t.allowOnly({"joint", "kind", "points"});
    return control::Reference(readSpline(t));
  }
  return std::nullopt;
}

// One [[reference]] of a joint that starts at `q0`: a step's and a piecewise reference's
// `initial` and a sinusoid's `offset` default to q0, so an unsaid start is where the joint is.
control::Reference readReference(const LocatedTable& t, double q0) {
  const std::string kind = t.string("kind", "step");
  if (kind == "step") {
    t.allowOnly({"joint", "kind", "value", "time", "initial"});
    control::StepReference r;
    return control::StepReference{t.number("value", r.value, kAnyAngle),
                                  t.number("time", r.time, kTime),
                                  t.number("initial", q0, kAnyAngle)};
  }
  if (kind == "pulse") {
    t.allowOnly({"joint", "kind", "start", "end", "amplitude"});
    control::PulseReference r;
    r.start = t.number("start", r.start, kTime);
    r.end = t.number("end", r.end, kTime);
    if (!(r.end > r.start)) t.fail("end", "must be after start");
    r.amplitude = t.number("amplitude", r.amplitude, kAnyAngle);
    return r;
  }
  if (kind == "sinusoid") {
    t.allowOnly({"joint", "kind", "amplitude", "angular_frequency", "phase", "offset"});
    control::SinusoidReference r;
    return control::SinusoidReference{
        t.number("amplitude", r.amplitude, kAnyAngle),
        t.number("angular_frequency", r.omega, closed(0, kMaxFrequency, "rad/s")),
        t.number("phase", r.phase, kAnyAngle), t.number("offset", q0, kAnyAngle)};
  }
  if (kind == "piecewise") {
    t.allowOnly({"joint", "kind", "initial", "holds"});
    control::PiecewiseConstantReference r;
    r.initial = t.number("initial", q0, kAnyAngle);
    double previous = 0;
    for (const LocatedTable& h : t.tables("holds")) {
      h.allowOnly({"time", "value"});
      const double time = h.number("time", 0, kTime);
      if (time < previous) h.fail("time", "must not be before the previous hold");
      previous = time;
      r.holds.push_back({time, h.number("value", 0, kAnyAngle)});
    }
    return r;
  }
  if (auto smooth = readRestToRest(t, kind, q0)) return *smooth;
  t.fail("kind", "must be step, pulse, sinusoid, piecewise, quintic, trapezoid or spline (got \"" +
                     kind + "\")");
}

// One entry per active joint from an array of tables with a `joint` key ([[torque]],
// [[reference]]): each joint at most once, read by `read(table, k)`; the others `fallback(k)`.
template <class Entry, class ReadEntry, class Fallback>
std::vector<Entry> readPerJoint(const LocatedTable& top, const std::string& key,
                                const model::ManipulatorParameters& p, Fallback fallback,
                                ReadEntry read) {
  const int n = p.armLinkCount();
  std::vector<std::optional<Entry>> given(n);
  for (const LocatedTable& t : top.tables(key)) {
    const int k = readJoint(t, p);
    if (given[k]) t.fail("joint", model::jointTitle(p, k) + " is given twice");
    given[k] = read(t, k);
  }
  std::vector<Entry> out;
  for (int k = 0; k < n; ++k) out.push_back(given[k] ? *given[k] : fallback(k));
  return out;
}

double startAngle(const Eigen::VectorXd& q0, int k) {
  return k < q0.size() ? q0[k] : 0.0;
}

}  // namespace

// Which active joint a [[reference]], [[torque]] or [[disturbance]] is for (index from 0): its
// number (`joint = 3`) or its name (`joint = "shoulder_lift_joint"`).
int readJoint(const LocatedTable& t, const model::ManipulatorParameters& p) {
  const int n = p.armLinkCount();
  const std::string names = model::jointNameList(p);
  if (!t.has("joint"))
    t.fail(t.where(), t.path(),
           "needs `joint`: a number, 2 for the first arm joint" +
               (names.empty() ? std::string() : ", or a name: " + names));
  if (const toml::node* node = t.node("joint"); node && node->is_string()) {
    const std::string name = t.string("joint", "");
    if (const auto k = model::jointByName(p, name)) return *k;
    t.fail("joint",
           "no joint is named \"" + name + "\" (" +
               (names.empty() ? "this system's joints have no names: give a number, 2 to " +
                                    std::to_string(n + 1)
                              : "the joints: " + names) +
               ")");
  }
  const NumberRange joints = closed(2, n + 1);
  const double j = t.number("joint", 0, closed(-1e300, 1e300));
  if (j != std::floor(j) || !joints.contains(j))
    t.fail("joint", "must be an active joint, 2 to " + std::to_string(n + 1) +
                        (names.empty() ? std::string() : ", or a name: " + names));
  return static_cast<int>(j) - 2;
}

std::vector<sim::TorqueProfile> readTorques(const LocatedTable& top,
                                            const model::ManipulatorParameters& p) {
  return readPerJoint<sim::TorqueProfile>(
      top, "torque", p, [](int) { return sim::TorqueProfile{}; },
      [](const LocatedTable& t, int) { return readTorque(t); });
}

std::vector<control::Reference> readReferences(const LocatedTable& top,
                                               const model::ManipulatorParameters& p,
                                               const Eigen::VectorXd& q0,
                                               std::vector<ReferenceOrigin>& origins) {
  origins.assign(p.armLinkCount(), ReferenceOrigin::Held);
  for (const LocatedTable& t : top.tables("reference")) {
    const int k = readJoint(t, p);
    const std::string kind = t.string("kind", "step");
    // A pulse starts at 0 and a spline at its first point: neither from the joint's angle.
    const bool start_given = kind == "sinusoid"                    ? t.has("offset")
                             : kind == "pulse" || kind == "spline" ? true
                                                                   : t.has("initial");
    origins[k] = start_given ? ReferenceOrigin::Given : ReferenceOrigin::StartFromInitial;
  }
  return readPerJoint<control::Reference>(
      top, "reference", p,
      [&](int k) {
        const double q = startAngle(q0, k);
        return control::Reference(control::StepReference{q, 0.0, q});
      },
      [&](const LocatedTable& t, int k) { return readReference(t, startAngle(q0, k)); });
}

}  // namespace spacearm::scenario
