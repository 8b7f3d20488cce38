// Writes a scenario as TOML with every value resolved, in the loader's own keys and order.
#include "scenario/ScenarioWriter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "base/JoinedText.h"
#include "model/JointNames.h"
#include "model/JointNumbering.h"
#include "scenario/ScenarioRun.h"

namespace spacearm::scenario {

namespace {

// The shortest decimal that reads back to x, always with a '.' or an exponent (a TOML float).
std::string num(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("resolvedScenarioToml: a non-finite number");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", u);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <class Container>
std::string list(const Container& values) {
  return "[" + base::joined(values, ", ", [](const auto& v) { return num(v); }) + "]";
}
// A disturbance's kind (a sinusoid only: step is the default), start, end (when it ends) and a
// sinusoid's frequency and phase.
std::string timeLawLines(const sim::DisturbanceTimeLaw& law, bool before) {
  const bool sinusoid = law.kind == sim::DisturbanceTimeLaw::Kind::Sinusoid;
  std::ostringstream o;
  if (before) {
    if (sinusoid) o << "kind = \"sinusoid\"\n";
    o << "start = " << num(law.start) << "\n";
    if (std::isfinite(law.end)) o << "end = " << num(law.end) << "\n";
  } else if (sinusoid) {
    o << "angular_frequency = " << num(law.angular_frequency) << "\nphase = " << num(law.phase)
      << "\n";
  }
  return o.str();
}

std::string vec3(const Eigen::Vector3d& v) {
  return list(std::vector<double>{v.x(), v.y(), v.z()});
}

// A body's `name`, and its joint's `joint_name` when the loader would not read the joint's name
// from the body's (JointInputReaders: the joint takes the link's name without one).
void writeNames(std::ostream& o, const model::ManipulatorParameters& p, std::size_t i) {
  const model::BodyParameters& b = p.bodies[i];
  if (!b.name.empty()) o << "name = " << quoted(b.name) << "\n";
  if (i == 0) return;
  const std::string joint = model::jointName(p, static_cast<int>(i) - 1);
  if (joint != b.name) o << "joint_name = " << quoted(joint) << "\n";
}

// A joint's limits, the keys it has (none: nothing).
void writeLimits(std::ostream& o, const model::JointLimits& l) {
  if (l.effort) o << "effort = " << num(*l.effort) << "  # N m\n";
  if (l.lower) o << "lower = " << num(*l.lower) << "  # rad\n";
  if (l.upper) o << "upper = " << num(*l.upper) << "  # rad\n";
  if (l.velocity) o << "velocity = " << num(*l.velocity) << "  # rad/s\n";
}

void writeBodies(std::ostream& o, const std::string& table, const model::ManipulatorParameters& p) {
  // The robot's name is the system's ([estimate] has none: the controller's model of the robot).
  if (!p.name.empty() && table == "system")
    o << "\n[" << table << "]\nname = " << quoted(p.name) << "\n";
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const model::BodyParameters& b = p.bodies[i];
    o << "\n[[" << table << ".body]]" << (i == 0 ? "  # the base" : "") << "\n";
    writeNames(o, p, i);
    o << "mass = " << num(b.mass) << "\n";
    const Eigen::Matrix3d& I = b.inertia;
    o << "inertia = "
      << list(std::vector<double>{I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)})
      << "  # Ixx, Iyy, Izz, Ixy, Ixz, Iyz\n";
    if (i > 0) o << "L = " << vec3(b.L) << "\n";
    o << "R = " << vec3(b.R) << "\n";
    if (i > 0) o << "axis = " << vec3(p.joint_axes[i - 1]) << "\n";
    if (i > 0 && i - 1 < p.joint_limits.size()) writeLimits(o, p.joint_limits[i - 1]);
  }
}

// `joint = 3`, with the joint's name beside it when it has one.
std::string jointLine(const model::ManipulatorParameters& p, int k) {
  const std::string name = model::jointName(p, k);
  return "joint = " + model::jointLabel(k) + (name.empty() ? "" : "  # " + name) + "\n";
}

void writeDisturbances(std::ostream& o, const Scenario& sc) {
  const auto& joints = sc.disturbances.joints;
  for (int k = 0; k < static_cast<int>(joints.size()); ++k)
    for (const sim::JointDisturbance& d : joints[k]) {
      const bool sinusoid = d.law.kind == sim::DisturbanceTimeLaw::Kind::Sinusoid;
      o << "\n[[disturbance]]\n"
        << jointLine(sc.system, k) << timeLawLines(d.law, true)
        << (sinusoid ? "amplitude = " : "value = ") << num(d.value) << "\n"
        << timeLawLines(d.law, false);
    }
  for (const sim::WrenchDisturbance& w : sc.disturbances.wrenches)
    o << "\n[[disturbance]]\non = \""
      << (w.wrench.body == plant::WrenchBody::Base ? "base" : "end-effector") << "\"\n"
      << timeLawLines(w.law, true) << "force = " << vec3(w.wrench.force)
      << "  # N, inertial frame\ntorque = " << vec3(w.wrench.torque) << "  # N m\n"
      << timeLawLines(w.law, false);
}

// Where the reference's start came from, said only by `show` (a case folder's file stays plain).
// gjm-rmrc follows no reference: a held joint moves as the task resolves it (docs/tasks.md).
std::string originNote(ReferenceOrigin origin, const control::Reference& r, bool task_law,
                       bool joint_laws) {
  const bool sinusoid = std::holds_alternative<control::SinusoidReference>(r.shape());
  switch (origin) {
    case ReferenceOrigin::Held:
      if (task_law && !joint_laws)
        return "# No [[reference]] names this joint, and gjm-rmrc follows none: the joint moves "
               "as J*'s inverse resolves the [[task]] (from its [initial] q).\n";
      if (task_law)
        return "# No [[reference]] names this joint: under the joint laws it holds its angle at "
               "the start ([initial] q); under gjm-rmrc it moves as J*'s inverse resolves the "
               "[[task]].\n";
      return "# No [[reference]] names this joint: it holds its angle at the start ([initial] "
             "q).\n";
    case ReferenceOrigin::StartFromInitial:
      return std::string("# `") + (sinusoid ? "offset" : "initial") +
             "` not given: the joint's angle at the start ([initial] q).\n";
    case ReferenceOrigin::Given:
      break;
  }
  return "";
}

void writeReference(std::ostream& o, const std::string& joint, const std::string& note,
                    const control::Reference& r) {
  o << "\n[[reference]]\n" << note << joint;
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, control::StepReference>) {
          o << "kind = \"step\"\nvalue = " << num(shape.value) << "\ntime = " << num(shape.time)
            << "\ninitial = " << num(shape.initial) << "\n";
        } else if constexpr (std::is_same_v<T, control::PulseReference>) {
          o << "kind = \"pulse\"\nstart = " << num(shape.start) << "\nend = " << num(shape.end)
            << "\namplitude = " << num(shape.amplitude) << "\n";
        } else if constexpr (std::is_same_v<T, control::SinusoidReference>) {
          o << "kind = \"sinusoid\"\namplitude = " << num(shape.amplitude)
            << "\nangular_frequency = " << num(shape.omega) << "\nphase = " << num(shape.phase)
            << "\noffset = " << num(shape.offset) << "\n";
        } else if constexpr (std::is_same_v<T, control::QuinticReference>) {
          o << "kind = \"quintic\"\ninitial = " << num(shape.initial)
            << "\nvalue = " << num(shape.value) << "\nstart = " << num(shape.start)
            << "\nend = " << num(shape.end) << "\n";
        } else if constexpr (std::is_same_v<T, control::TrapezoidReference>) {
          o << "kind = \"trapezoid\"\ninitial = " << num(shape.initial)
            << "\nvalue = " << num(shape.value) << "\nstart = " << num(shape.start)
            << "\nmax_rate = " << num(shape.max_rate)
            << "\nmax_acceleration = " << num(shape.max_acceleration) << "\n";
        } else if constexpr (std::is_same_v<T, control::SplineReference>) {
          o << "kind = \"spline\"\npoints = [";
          o << base::joined(shape.points, ", ", [](const auto& p) {
            return "[" + num(p.time) + ", " + num(p.value) + "]";
          });
          o << "]  # [t (s), q (rad)]\n";
        } else {
          o << "kind = \"piecewise\"\ninitial = " << num(shape.initial) << "\nholds = [";
          o << base::joined(shape.holds, ", ", [](const auto& h) {
            return "{ time = " + num(h.time) + ", value = " + num(h.value) + " }";
          });
          o << "]\n";
        }
      },
      r.shape());
}

template <class Term>
std::string rules(const control::RuleTable<Term>& table, const char* symbols) {
  const auto row = [symbols](const auto& terms) {
    std::string s = "\"";
    for (const Term t : terms) s += symbols[static_cast<int>(t)];
    return s + "\"";
  };
  return "[" + base::joined(table, ", ", row) + "]";
}

void writeFuzzyInput(std::ostream& o, const std::string& name,
                     const control::FuzzyInputParameters& p) {
  o << "\n[control.fuzzy." << name << "]\ncentres = " << list(p.centres)
    << "\nsigma = " << num(p.sigma)
    << "\nuniverse = " << list(std::vector<double>{p.universe_min, p.universe_max}) << "\n";
}

// A number for every joint, or the array of one per active joint.
std::string perJoint(const std::vector<double>& joints, double all) {
  return joints.empty() ? num(all) : list(joints);
}

// One field of per-joint structs (their `field` joint by joint), or the one for all.
template <class T, class Field>
std::string perJoint(const std::vector<T>& joints, const T& all, Field field) {
  std::vector<double> values;
  for (const T& j : joints) values.push_back(j.*field);
  return perJoint(values, all.*field);
}

void writeFixedGains(std::ostream& o, const std::string& name,
                     const control::FixedGainParameters& g) {
  using N = control::NormalizedGains;
  const auto& joints = g.joint_normalized;
  o << "\n[control." << name << "]\nKPN = " << perJoint(joints, g.normalized, &N::KPN)
    << "\nKDN = " << perJoint(joints, g.normalized, &N::KDN)
    << "\nalpha = " << perJoint(joints, g.normalized, &N::alpha) << "\n";
  if (!g.joint_scale.empty()) o << "scale = " << list(g.joint_scale) << "\n";
}

// What gain_scale = "inertia" chose: a comment, since its factors are written out as numbers.
void writeGainScale(std::ostream& o, const GainScale& s) {
  o << "# gain_scale = \"inertia\" chose these (applied to pid's scale and to k1, k2 above):\n"
    << "# M*_jj at the initial pose = " << list(s.inertia) << "  # kg m^2\n"
    << "# paper's arm (Table 4, q = 0) max M*_jj = " << num(s.paper_inertia) << "  # kg m^2\n"
    << "# scale s_j = M*_jj / that = " << list(s.factor) << "\n";
}

bool lists(const Scenario& sc, control::ControllerKind controller) {
  return std::find(sc.controllers.begin(), sc.controllers.end(), controller) !=
         sc.controllers.end();
}

// [control] torque_limit by joint number and saturate, when given (a case without stays as it was).
void writeTorqueLimits(std::ostream& o, const Scenario& sc) {
  std::vector<std::string> given;
  for (std::size_t k = 0; k < sc.torque_limits.size(); ++k)
    if (sc.torque_limits[k])
      given.push_back(model::jointLabel(static_cast<int>(k)) + " = " + num(*sc.torque_limits[k]));
  if (!given.empty()) o << "torque_limit = { " << base::joined(given, ", ") << " }  # N m\n";
  if (!sc.saturate) o << "saturate = false\n";
  if (sc.anti_windup) o << "anti_windup = \"clamp\"\n";
}

// The [control] table: every constant of the laws the scenario lists (a sub-table no listed law
// reads would only draw a warning).
void writeControl(std::ostream& o, const Scenario& sc) {
  const control::ControllerSettings& c = sc.control;
  o << "\n[control]\n";
  if (sc.sample_rate)
    o << "mode = \"sampled\"\nrate = " << num(*sc.sample_rate) << "  # Hz\n";
  else
    o << "mode = \"continuous\"\n";
  const control::SlidingModeParameters& sm = c.sliding_mode;
  o << "k1 = " << perJoint(sm.joint_k1, sm.k1) << "\nk2 = " << perJoint(sm.joint_k2, sm.k2)
    << "\ndelta = " << perJoint(sm.joint_delta, sm.delta) << "\nrobust_term = "
    << (c.sliding_mode.robust_term == control::RobustTerm::Saturation ? "\"sat\"" : "\"sgn\"")
    << "\n";
  writeTorqueLimits(o, sc);
  if (sc.gain_scale) writeGainScale(o, *sc.gain_scale);
  const std::vector<control::ControllerKind> laws =
      control::lawsEvaluated(sc.controllers, c.rmrc_joint_law);
  const auto reads = [&](control::ControlTable t) { return control::anyReads(laws, t); };
  const bool fuzzy = reads(control::ControlTable::Fuzzy);
  // The default joint law, ctc, is left unsaid so that the files of ctc runs keep their bytes.
  if (reads(control::ControlTable::GjmRmrc) && c.rmrc_joint_law != control::ControllerKind::Ctc)
    o << "\n[control.gjm-rmrc]\njoint_law = \"" << control::nameOf(c.rmrc_joint_law) << "\"\n";
  if (reads(control::ControlTable::GainRanges)) {
    using R = control::GainRanges;
    const control::GainRanges& r = c.fuzzy.ranges;
    const auto& j = c.fuzzy.joint_ranges;
    o << "\n[control.gain_ranges]\nKP_min = " << perJoint(j, r, &R::KP_min)
      << "\nKP_max = " << perJoint(j, r, &R::KP_max) << "\nKD_min = " << perJoint(j, r, &R::KD_min)
      << "\nKD_max = " << perJoint(j, r, &R::KD_max) << "\n";
  }
  if (fuzzy) {
    const control::FuzzySchedulerParameters& f = c.fuzzy;
    o << "\n[control.fuzzy]\nclamp_to_universe = " << (f.clamp_to_universe ? "true" : "false")
      << "\nsmall = " << num(f.small) << "\nbig = " << num(f.big)
      << "\nalpha_levels = " << list(f.alpha_levels) << "\nKPN_rules = " << rules(f.KPN_rules, "SB")
      << "\nKDN_rules = " << rules(f.KDN_rules, "SB")
      << "\nalpha_rules = " << rules(f.alpha_rules, "123") << "\n";
    writeFuzzyInput(o, "error", f.error);
    writeFuzzyInput(o, "error_rate", f.error_rate);
  }
  if (reads(control::ControlTable::Smpid)) writeFixedGains(o, "smpid", c.smpid);
  if (reads(control::ControlTable::Pid)) writeFixedGains(o, "pid", c.pid.gains);
  if (reads(control::ControlTable::Ctc))
    o << "\n[control.ctc]\nomega = " << perJoint(c.ctc.joint_omega, c.ctc.omega) << "  # rad/s\n";
  if (reads(control::ControlTable::Literal))
    o << "\n[control.literal]\nlambda1 = " << num(c.literal.lambda1)
      << "\nlambda2 = " << num(c.literal.lambda2) << "\nlambda3 = " << num(c.literal.lambda3)
      << "\nrobust_sign = " << num(c.literal.robust_sign) << "\n";
}

void writeTorque(std::ostream& o, const std::string& joint, const sim::TorqueProfile& p) {
  o << "\n[[torque]]\n" << joint << "constant = " << num(p.constant) << "\nsteps = [";
  o << base::joined(p.steps, ", ", [](const sim::TorqueStep& s) {
    return "{ value = " + num(s.value) + ", start = " + num(s.start) + " }";
  });
  o << "]\nsinusoids = [";
  o << base::joined(p.sinusoids, ", ", [](const auto& s) {
    return "{ amplitude = " + num(s.amplitude) +
           ", angular_frequency = " + num(s.angular_frequency) + ", phase = " + num(s.phase) + " }";
  });
  o << "]\n";
}

void writeReportSettings(std::ostream& o, const ReportSettings& r) {
  o << "\n[report]\n";
  if (r.title) o << "title = " << quoted(*r.title) << "\n";
  if (r.figures_for) {
    o << "figures_for = [" << base::joined(*r.figures_for, ", ", [&](control::ControllerKind c) {
      return quoted(control::nameOf(c));
    }) << "]\n";
  }
  if (r.view == "angles")
    o << "view = " << list(std::vector<double>{r.view_azimuth_deg, r.view_elevation_deg})
      << "  # azimuth, elevation (deg)\n";
  else
    o << "view = " << quoted(r.view) << "\n";
}

// Only when the file had one: [sweep] changes no run, and a report's scenario.toml stays as it was.
void writeSweepSettings(std::ostream& o, const std::optional<SweepSettings>& s) {
  if (!s) return;
  o << "\n[sweep]\nruns = " << s->runs << "\nspread = " << num(s->spread) << "\nseed = " << s->seed
    << "\nparameters = [" << base::joined(s->parameters, ", ", quoted)
    << "]\ndistribution = " << quoted(s->distribution) << "\n";
}

// Why the runs' integrator is what it is, when the file did not give it (docs/integrator.md).
std::string integratorNote(const Scenario& sc) {
  switch (sc.integrator_origin) {
    case IntegratorOrigin::Given:
      break;
    case IntegratorOrigin::OpenLoopDefault:
      return std::string(
                 "chosen (the file gives no method or accuracy): open-loop runs are smooth, "
                 "dop853 at 1e-12 (8th order; the verification accuracy) keeps their rows within "
                 "~1e-9 rad of a converged solution at a third of rk-merson's cost "
                 "(docs/integrator.md)") +
             (sc.controllers.size() > 1 ? "; the closed loops listed beside one run at it too"
                                        : "");
    case IntegratorOrigin::ClosedLoopDefault:
      return "chosen (the file gives no method or accuracy): continuous closed loops are stiff "
             "once they settle, cpodes at 1e-10 keeps every metric within ~1e-4 of rk-merson at "
             "1e-12 at a few per cent of its cost (docs/integrator.md)";
    case IntegratorOrigin::SampledDefault:
      return "chosen (the file gives no method or accuracy): under sampled control each sample "
             "interval is the plant under held torques, not stiff; rk-merson at 1e-10 keeps every "
             "metric "
             "within ~1e-5 of 1e-12 (docs/integrator.md)";
    case IntegratorOrigin::SampledInsteadOfBdf:
      return "the file's cpodes would restart at every control sample: sampled runs use "
             "rk-merson at the file's accuracy (docs/integrator.md)";
  }
  return "";
}

void writeTask(std::ostream& o, const control::EndEffectorTask& t) {
  o << "\n[[task]]\nstart = " << num(t.start) << "  # s\nduration = " << num(t.duration)
    << "  # s\n";
  if (t.path == control::TaskPath::Linear) {
    o << "path = \"linear\"\ntarget = " << vec3(t.target) << "  # m, in G\n";
  } else {
    o << "path = \"circular\"\ncenter = " << vec3(t.center)
      << "  # m, in G\naxis = " << vec3(t.axis) << "\nangle = " << num(t.angle) << "  # rad\n";
  }
  if (t.orientation_rpy)
    o << "orientation = " << vec3(*t.orientation_rpy) << "  # roll, pitch, yaw\n";
  o << "mode = " << (t.mode == control::TaskMode::Rns ? "\"rns\"" : "\"rmrc\"")
    << "\ngain = " << num(t.gain) << "  # 1/s\ndamping = " << num(t.damping) << "\n";
}

}  // namespace

std::string resolvedScenarioToml(const Scenario& sc, bool say_origins) {
  std::ostringstream o;
  o << "# The resolved scenario: every value the run uses, defaults written out.\n";
  o << "name = " << quoted(sc.name) << "\n";
  if (!sc.description.empty()) o << "description = " << quoted(sc.description) << "\n";
  o << "plant = " << (sc.plant == plant::PlantKind::Dem ? "\"dem\"" : "\"free-floating\"") << "\n";
  if (say_origins)
    o << (baseMotionFor(sc) == plant::BaseMotion::Planar
              ? "# The base moves in the xy-plane: the arm and its inputs stay there (3 base "
                "coordinates, not 7).\n"
              : "# The base moves freely in space (6 degrees of freedom).\n");
  o << "duration = " << num(sc.run.duration) << "  # s\n";
  o << "output_interval = " << num(sc.run.output_interval) << "  # s\n";
  o << "controllers = [" << base::joined(sc.controllers, ", ", [&](control::ControllerKind c) {
    return quoted(control::nameOf(c));
  }) << "]\n";

  const sim::IntegratorSettings& is = sc.run.integrator;
  o << "\n[integrator]\n";
  if (say_origins && sc.integrator_origin != IntegratorOrigin::Given)
    o << "# " << integratorNote(sc) << "\n";
  o << "method = " << quoted(sim::toString(is.method)) << "\naccuracy = " << num(is.accuracy)
    << "\nconstraint_tolerance = " << num(is.constraint_tolerance)
    << "\nmax_step = " << num(is.max_step) << "  # s; 0: no limit"
    << "\nmax_steps = " << is.max_steps
    << "\ninterpolate_output = " << (is.interpolate_output ? "true" : "false") << "\n";

  const plant::InitialConditions& ic = sc.initial;
  const int n = sc.system.armLinkCount();
  std::vector<double> q(n, 0.0), dq(n, 0.0);
  for (int k = 0; k < n && k < ic.q.size(); ++k) q[k] = ic.q[k];
  for (int k = 0; k < n && k < ic.dq.size(); ++k) dq[k] = ic.dq[k];
  o << "\n[initial]\nq = " << list(q) << "  # rad\ndq = " << list(dq) << "  # rad/s\n"
    << "base_attitude = "
    << list(std::vector<double>{ic.base_attitude.w(), ic.base_attitude.x(), ic.base_attitude.y(),
                                ic.base_attitude.z()})
    << "  # w, x, y, z\nbase_angular_velocity = " << vec3(ic.base_angular_velocity)
    << "  # rad/s\n";

  writeBodies(o, "system", sc.system);

  const bool open_loop = lists(sc, control::ControllerKind::OpenLoop);
  const bool closed_loop = sc.controllers.size() > (open_loop ? 1u : 0u);
  const model::ManipulatorParameters& p = sc.system;
  if (open_loop)
    for (int k = 0; k < static_cast<int>(sc.torques.size()); ++k)
      writeTorque(o, jointLine(p, k), sc.torques[k]);
  if (closed_loop) {
    const bool task_law = lists(sc, control::ControllerKind::GjmRmrc);
    const bool joint_laws = sc.controllers.size() > (open_loop ? 1u : 0u) + (task_law ? 1u : 0u);
    for (int k = 0; k < static_cast<int>(sc.references.size()); ++k) {
      const auto at = static_cast<std::size_t>(k);
      const ReferenceOrigin origin = say_origins && at < sc.reference_origins.size()
                                         ? sc.reference_origins[at]
                                         : ReferenceOrigin::Given;
      writeReference(o, jointLine(p, k), originNote(origin, sc.references[k], task_law, joint_laws),
                     sc.references[k]);
    }
    writeDisturbances(o, sc);
    writeControl(o, sc);
    if (sc.estimate) writeBodies(o, "estimate", *sc.estimate);
    if (sc.task) writeTask(o, *sc.task);
  }
  writeReportSettings(o, sc.report);
  writeSweepSettings(o, sc.sweep);
  return o.str();
}

}  // namespace spacearm::scenario
