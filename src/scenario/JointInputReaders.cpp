// The inputs per active joint: prescribed torques ([[torque]]), references ([[reference]]) and
// disturbances ([[disturbance]]).
#include "scenario/JointInputReaders.h"

#include <cmath>

#include "model/JointNumbering.h"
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

control::Reference readReference(const LocatedTable& t) {
  const std::string kind = t.string("kind", "step");
  if (kind == "step") {
    t.allowOnly({"joint", "kind", "value", "time", "initial"});
    control::StepReference r;
    return control::StepReference{t.number("value", r.value, kAnyAngle),
                                  t.number("time", r.time, kTime),
                                  t.number("initial", r.initial, kAnyAngle)};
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
        t.number("phase", r.phase, kAnyAngle), t.number("offset", r.offset, kAnyAngle)};
  }
  if (kind == "piecewise") {
    t.allowOnly({"joint", "kind", "initial", "holds"});
    control::PiecewiseConstantReference r;
    r.initial = t.number("initial", 0, kAnyAngle);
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
  t.fail("kind", "must be step, pulse, sinusoid or piecewise (got \"" + kind + "\")");
}

// Which active joint a [[reference]], [[torque]] or [[disturbance]] is for (index from 0).
int readJoint(const LocatedTable& t, int n) {
  if (!t.has("joint")) t.fail(t.where(), t.path(), "needs `joint` (2 for the first arm joint)");
  const NumberRange joints = closed(2, n + 1);
  const double j = t.number("joint", 0, closed(-1e300, 1e300));
  if (j != std::floor(j) || !joints.contains(j))
    t.fail("joint", "must be an active joint, 2 to " + std::to_string(n + 1));
  return static_cast<int>(j) - 2;
}

// One entry per active joint from an array of tables with a `joint` key ([[torque]],
// [[reference]]): each joint at most once, the others keep `fallback`.
template <class Entry, class ReadEntry>
std::vector<Entry> readPerJoint(const LocatedTable& top, const std::string& key, int n,
                                Entry fallback, ReadEntry read) {
  std::vector<Entry> out(n, fallback);
  std::vector<bool> seen(n, false);
  for (const LocatedTable& t : top.tables(key)) {
    const int k = readJoint(t, n);
    if (seen[k]) t.fail("joint", "joint " + model::jointLabel(k) + " is given twice");
    seen[k] = true;
    out[k] = read(t);
  }
  return out;
}

}  // namespace

std::vector<sim::TorqueProfile> readTorques(const LocatedTable& top, int n) {
  return readPerJoint(top, "torque", n, sim::TorqueProfile{}, readTorque);
}

std::vector<control::Reference> readReferences(const LocatedTable& top, int n) {
  return readPerJoint(top, "reference", n,
                      control::Reference(control::StepReference{0.0, 0.0, 0.0}), readReference);
}

// [[disturbance]]: any number of steps per joint.
std::vector<std::vector<sim::TorqueStep>> readDisturbances(const LocatedTable& top, int n) {
  std::vector<std::vector<sim::TorqueStep>> out(n);
  for (const LocatedTable& t : top.tables("disturbance")) {
    t.allowOnly({"joint", "start", "value"});
    const int k = readJoint(t, n);
    out[k].push_back({t.number("value", 0, kAnyTorque), t.number("start", 0, kTime)});
  }
  return out;
}

}  // namespace spacearm::scenario
