// The [[disturbance]] tables, read into the plant's disturbances (docs/scenarios.md).
#include "scenario/DisturbanceReaders.h"

#include <limits>
#include <string>

#include "scenario/JointInputReaders.h"
#include "scenario/ScenarioLimits.h"

namespace spacearm::scenario {

namespace {

// `kind`, `start`, `end` and a sinusoid's `angular_frequency` and `phase`.
sim::DisturbanceTimeLaw readTimeLaw(const LocatedTable& t, const std::string& kind) {
  sim::DisturbanceTimeLaw law;
  law.kind = kind == "sinusoid" ? sim::DisturbanceTimeLaw::Kind::Sinusoid
                                : sim::DisturbanceTimeLaw::Kind::Step;
  law.start = t.number("start", 0, kTime);
  if (t.has("end")) {
    law.end = t.number("end", 0, kTime);
    if (!(law.end > law.start)) t.fail("end", "must be after start");
  }
  if (law.kind == sim::DisturbanceTimeLaw::Kind::Sinusoid) {
    law.angular_frequency =
        t.number("angular_frequency", law.angular_frequency, closed(0, kMaxFrequency, "rad/s"));
    law.phase = t.number("phase", 0, kAnyAngle);
  }
  return law;
}

plant::WrenchBody readWrenchBody(const LocatedTable& t) {
  const std::string on = t.string("on", "");
  if (on == "end-effector") return plant::WrenchBody::EndEffector;
  if (on == "base") return plant::WrenchBody::Base;
  t.fail("on", "must be \"end-effector\" or \"base\" (got \"" + on + "\")");
}

}  // namespace

sim::Disturbances readDisturbances(const LocatedTable& top, const model::ManipulatorParameters& p,
                                   plant::PlantKind plant) {
  sim::Disturbances out;
  out.joints.resize(p.armLinkCount());
  for (const LocatedTable& t : top.tables("disturbance")) {
    const std::string kind = t.string("kind", "step");
    if (kind != "step" && kind != "sinusoid")
      t.fail("kind", "must be step or sinusoid (got \"" + kind + "\")");
    const bool sinusoid = kind == "sinusoid";
    if (t.has("on")) {
      if (plant == plant::PlantKind::Dem)
        t.fail("on",
               "the DEM takes torques on its joints only: its pivot is the system's centre of "
               "mass, which an external force would move (use plant = \"free-floating\")");
      if (t.has("joint"))
        t.fail("on", "a disturbance is on a joint (`joint`) or a body (`on`), not both");
      if (sinusoid)
        t.allowOnly(
            {"on", "kind", "force", "torque", "start", "end", "angular_frequency", "phase"});
      else
        t.allowOnly({"on", "kind", "force", "torque", "start", "end"});
      if (!t.has("force") && !t.has("torque"))
        t.fail(t.where(), t.path(),
               "needs `force` (N) or `torque` (N m), [x, y, z] in the inertial frame");
      sim::WrenchDisturbance w;
      w.wrench.body = readWrenchBody(t);
      w.wrench.force = t.vec3("force", Eigen::Vector3d::Zero(), kAnyForce);
      w.wrench.torque = t.vec3("torque", Eigen::Vector3d::Zero(), kAnyTorque);
      w.law = readTimeLaw(t, kind);
      out.wrenches.push_back(w);
      continue;
    }
    if (sinusoid)
      t.allowOnly({"joint", "kind", "amplitude", "start", "end", "angular_frequency", "phase"});
    else
      t.allowOnly({"joint", "kind", "value", "start", "end"});
    const int k = readJoint(t, p);
    sim::JointDisturbance d;
    d.value = t.number(sinusoid ? "amplitude" : "value", 0, kAnyTorque);
    d.law = readTimeLaw(t, kind);
    out.joints[k].push_back(d);
  }
  return out;
}

}  // namespace spacearm::scenario
