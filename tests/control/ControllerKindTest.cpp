// The kinds' names, and their traits checked against the controllers the factory builds.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <set>
#include <stdexcept>

#include "control/ControllerFactory.h"
#include "control/ControllerKind.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"

namespace spacearm::control {
namespace {

// The paper's system (Table 4) and a step on each joint, as in the paper's step case.
model::DemParameters paperModel(double mass_scale = 1.0) {
  model::ManipulatorParameters p = model::table4();
  for (auto& b : p.bodies) b.mass *= mass_scale;
  return model::mapToDem(p);
}
std::vector<Reference> steps() {
  return {StepReference{1.0, 0.0}, StepReference{0.5, 0.0}};
}

// The law's output at t = 1 with the arm at q = (q2, 0.2), moving, a little integral built up.
ControlOutput outputOf(const ControllerSettings& s, double q2 = 0.1,
                       const model::DemParameters& estimate = paperModel()) {
  auto c = makeController(s, estimate, steps());
  ControlInput in;
  in.t = 1.0;
  in.q = Eigen::Vector2d(q2, 0.2);
  in.dq = Eigen::Vector2d(0.3, -0.1);
  in.z = Eigen::VectorXd::Constant(c->integralStateSize(), 0.05);
  ControlOutput out;
  c->evaluate(in, out);
  return out;
}

bool differ(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() > 1e-9 * (1 + a.norm());
}
// Whether anything the law acts with differs (NaN gains, ctc's normalised ones, compare equal).
bool differ(const ControlOutput& a, const ControlOutput& b) {
  return differ(a.tau, b.tau) || differ(a.KP, b.KP) || differ(a.KD, b.KD) || differ(a.KI, b.KI);
}

ControllerSettings settingsOf(ControllerKind kind) {
  ControllerSettings s;
  s.kind = kind;
  if (kind == ControllerKind::GjmRmrc) {
    // A target off the arm's start, so that the law moves it (the planar arm's J* is 3 x 2).
    s.rmrc = GjmRmrcSettings{};
    s.rmrc->arm = model::table4();
    s.rmrc->initial_q = Eigen::Vector2d(0.1, 0.2);
    s.rmrc->task.target = Eigen::Vector3d(1.0, 1.0, 0.0);
  }
  return s;
}

// What a scenario file's sub-table sets, changed as the loader would set it.
void changeTable(ControlTable table, ControllerSettings& s) {
  switch (table) {
    case ControlTable::GainRanges:
      s.fuzzy.ranges.KP_max = 20;
      s.smpid.ranges = s.pid.gains.ranges = s.fuzzy.ranges;
      return;
    case ControlTable::Fuzzy:
      s.fuzzy.small = 0.2;
      s.fuzzy.big = 0.7;
      return;
    case ControlTable::Smpid:
      s.smpid.normalized.KPN = 0.9;
      return;
    case ControlTable::Pid:
      s.pid.gains.normalized.KPN = 0.1;
      return;
    case ControlTable::Ctc:
      s.ctc.omega = 2.0;
      return;
    case ControlTable::Literal:
      s.literal.lambda2 = 3.0;
      return;
    case ControlTable::GjmRmrc:
      s.rmrc_joint_law = s.rmrc_joint_law == ControllerKind::Smpid ? ControllerKind::Pid
                                                                    : ControllerKind::Smpid;
      return;
  }
}

TEST(ControllerKind, EveryNameRoundTripsAndIsItsOwn) {
  std::set<std::string> names;
  for (ControllerKind k : allControllerKinds()) {
    EXPECT_EQ(controllerKindNamed(nameOf(k)), k) << nameOf(k);
    EXPECT_TRUE(names.insert(nameOf(k)).second) << nameOf(k) << " twice";
  }
  EXPECT_EQ(names.size(), 7u);
  EXPECT_EQ(joinedNames(allControllerKinds()),
            "fsmpid, smpid, pid, ctc, fsmpid-literal, gjm-rmrc, open-loop");
}

TEST(ControllerKind, UnknownNamesAreRefused) {
  for (const char* name :
       {"", "lqr", "FSMPID", "fsmpid ", "open loop", "open-loop-push", "smpid\n"})
    EXPECT_FALSE(controllerKindNamed(name).has_value()) << '"' << name << '"';
}

TEST(ControllerKind, OnlyOpenLoopIsNoController) {
  for (ControllerKind k : allControllerKinds()) {
    const bool open_loop = traitsOf(k).open_loop;
    EXPECT_EQ(open_loop, traitsOf(k).family == LawFamily::PrescribedTorque) << nameOf(k);
    EXPECT_EQ(open_loop, traitsOf(k).reads.empty()) << nameOf(k);
    if (open_loop) {
      EXPECT_THROW(makeController(settingsOf(k), paperModel(), steps()), std::invalid_argument);
    } else {
      EXPECT_EQ(makeController(settingsOf(k), paperModel(), steps())->name(), nameOf(k));
    }
  }
  const auto closed = controllerKinds();
  EXPECT_EQ(closed.size() + 1, allControllerKinds().size());
}

// The robust term k2 f(S / delta) acts on the sliding surface: only a law that has one moves
// with k2.
TEST(ControllerKind, SlidingSurfaceLawsActOnS) {
  for (ControllerKind k : controllerKinds()) {
    ControllerSettings s = settingsOf(k);
    const ControlOutput base = outputOf(s);
    s.sliding_mode.k2 *= 3;
    EXPECT_EQ(differ(base.tau, outputOf(s).tau), traitsOf(k).sliding_surface) << nameOf(k);
  }
}

// Scheduled gains move with the error (and have partial derivatives); fixed ones do not.
TEST(ControllerKind, FuzzyScheduledGainsVaryWithTheError) {
  for (ControllerKind k : controllerKinds()) {
    const ControllerSettings s = settingsOf(k);
    const ControlOutput near = outputOf(s, 0.95), far = outputOf(s, 0.1);
    const bool varies = differ(near.KP, far.KP) || differ(near.KD, far.KD);
    EXPECT_EQ(varies, traitsOf(k).fuzzy_scheduled) << nameOf(k);
    const double slopes = near.KP_e.norm() + near.KP_de.norm() + near.KD_e.norm() +
                          near.KD_de.norm() + far.KP_e.norm() + far.KD_de.norm();
    EXPECT_EQ(slopes > 0, traitsOf(k).fuzzy_scheduled) << nameOf(k);
  }
}

// The model-free PID alone does not compute with the controller's model.
TEST(ControllerKind, OnlyThePidFamilyIsModelFree) {
  for (ControllerKind k : controllerKinds()) {
    const ControllerSettings s = settingsOf(k);
    const bool model_free = !differ(outputOf(s).tau, outputOf(s, 0.1, paperModel(1.5)).tau);
    EXPECT_EQ(model_free, traitsOf(k).family == LawFamily::Pid) << nameOf(k);
  }
}

// A kind reads a [control] sub-table exactly when what the table sets changes its law; gjm-rmrc
// reads its own and those of the joint law under it, whichever that is.
TEST(ControllerKind, ReadsTheTablesThatChangeItsLaw) {
  for (ControllerKind k : controllerKinds())
    for (ControllerKind joint_law : jointLawKinds()) {
      if (k != ControllerKind::GjmRmrc && joint_law != ControllerKind::Ctc) continue;
      for (ControlTable table : allControlTables()) {
        ControllerSettings s = settingsOf(k);
        s.rmrc_joint_law = joint_law;
        const ControlOutput base = outputOf(s);
        changeTable(table, s);
        EXPECT_EQ(differ(base, outputOf(s)), anyReads(lawsEvaluated({k}, joint_law), table))
            << nameOf(k) << " over " << nameOf(joint_law) << " and [control." << keyOf(table)
            << "]";
      }
    }
}

// The tunable kinds are the ones whose normalised gains are their own fixed parameters.
TEST(ControllerKind, TunableKindsHaveFixedGainsOfTheirOwn) {
  for (ControllerKind k : controllerKinds()) {
    const ControllerTraits& t = traitsOf(k);
    const bool own_fixed_gains =
        anyReads({k}, ControlTable::Smpid) || anyReads({k}, ControlTable::Pid);
    EXPECT_EQ(t.tunable_gains, own_fixed_gains) << nameOf(k);
    EXPECT_FALSE(t.tunable_gains && t.fuzzy_scheduled) << nameOf(k);
  }
}

TEST(ControllerKind, ReadersOfATableAreInKindOrder) {
  EXPECT_EQ(joinedNames(readersOf(ControlTable::GainRanges)), "fsmpid, smpid, pid, fsmpid-literal");
  EXPECT_EQ(joinedNames(readersOf(ControlTable::Literal)), "fsmpid-literal");
  for (ControlTable table : allControlTables())
    EXPECT_FALSE(readersOf(table).empty()) << keyOf(table);
}

}  // namespace
}  // namespace spacearm::control
