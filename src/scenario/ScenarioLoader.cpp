// The TOML schema of a scenario file, read field by field with located errors.
#include "scenario/ScenarioLoader.h"

#include "model/JointNumbering.h"
#include "model/RigidInertia.h"
#include "scenario/CaseName.h"
#include "scenario/EmbeddedScenarios.h"
#include "scenario/UrdfArm.h"

#include <toml++/toml.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

namespace spacearm::scenario {

namespace {

using Location = toml::source_region;

// The allowed values of a number: [lo, hi], either end open; the message names it with its unit.
// The bounds keep every run finite in work and memory (docs/command-line.md, "Limits").
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  const char* unit = "";

  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%c%g, %g%c%s%s", lo_open ? '(' : '[', lo, hi,
                  hi_open ? ')' : ']', *unit ? " " : "", unit);
    return buf;
  }
};

Range closed(double lo, double hi, const char* unit = "") {
  return {lo, hi, false, false, unit};
}
Range positiveUpTo(double hi, const char* unit = "") {
  return {0, hi, true, false, unit};
}

constexpr double kMaxTime = 1e5;       // s: any time or duration
constexpr double kMaxRows = 1e6;       // output rows of a run (duration / output_interval)
constexpr double kMaxSamples = 1e7;    // control samples of a sampled run (duration * rate)
constexpr double kMaxTorque = 1e6;     // N m: prescribed torques and disturbances
constexpr double kMaxAngle = 1e3;      // rad: joint angles and reference values
constexpr double kMaxRate = 1e3;       // rad/s: joint and base rates
constexpr double kMaxFrequency = 1e4;  // rad/s: sinusoids
constexpr double kMaxMass = 1e9;       // kg
constexpr double kMaxInertia = 1e12;   // kg m^2
constexpr double kMaxLength = 1e3;     // m
constexpr double kMaxGain = 1e6;       // gains and gain ranges
constexpr int kMaxArmLinks = 32;
const Range kTime = closed(0, kMaxTime, "s");
const Range kAnyTorque = closed(-kMaxTorque, kMaxTorque, "N m");
const Range kAnyAngle = closed(-kMaxAngle, kMaxAngle, "rad");
const Range kAnyRate = closed(-kMaxRate, kMaxRate, "rad/s");
const Range kGain = closed(0, kMaxGain);

// A number in a message, as short as it reads.
std::string shortText(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// A table being read, with its dotted path for messages.
class Table {
 public:
  Table(const toml::table& t, std::string path, const std::string& file)
      : t_(t), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const Location& where, const std::string& key,
                         const std::string& what) const {
    throw ScenarioError(file_, static_cast<int>(where.begin.line),
                        static_cast<int>(where.begin.column), key, what);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const toml::node* n = t_.get(key);
    fail(n ? n->source() : t_.source(), qualified(key), what);
  }
  std::string qualified(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  // Every key must be one of `known`; the first that is not is an error at its own position.
  void allowOnly(std::initializer_list<std::string_view> known) const {
    for (auto&& [k, v] : t_) {
      bool ok = false;
      for (auto name : known) ok = ok || k.str() == name;
      if (!ok) fail(k.source(), qualified(std::string(k.str())), "unknown key");
    }
  }

  bool has(const std::string& key) const { return t_.contains(key); }
  bool isArray(const std::string& key) const {
    const toml::node* n = t_.get(key);
    return n && n->is_array();
  }

  // A number in `range` (the message says which range, and what was given).
  double number(const std::string& key, double fallback, const Range& range) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    const double x = asNumber(*n, qualified(key));
    if (!range.contains(x)) fail(key, "must be in " + range.text() + " (got " + text(x) + ")");
    return x;
  }
  // A whole number in `range`.
  long integer(const std::string& key, long fallback, const Range& range) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    const double x = number(key, static_cast<double>(fallback), range);
    if (x != std::floor(x)) fail(key, "must be a whole number (got " + text(x) + ")");
    return static_cast<long>(x);
  }
  bool boolean(const std::string& key, bool fallback) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, "must be true or false, not " + typeName(*n));
    return *n->value<bool>();
  }
  std::vector<std::string> strings(const std::string& key, std::size_t size,
                                   std::vector<std::string> fallback) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be an array of strings, not " + typeName(*n));
    if (size && a->size() != size)
      fail(key, "must have " + std::to_string(size) + " entries (got " + std::to_string(a->size()) +
                    ")");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node* e = a->get(i);
      if (!e->is_string())
        fail(e->source(), qualified(key) + "[" + std::to_string(i) + "]",
             "must be a string, not " + typeName(*e));
      out.emplace_back(*e->value<std::string_view>());
    }
    return out;
  }
  const toml::node* node(const std::string& key) const { return t_.get(key); }
  std::string string(const std::string& key, const std::string& fallback) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(key, "must be a string, not " + typeName(*n));
    return std::string(*n->value<std::string_view>());
  }
  // A list of numbers of one of the allowed lengths.
  std::vector<double> numbers(const std::string& key, std::initializer_list<std::size_t> sizes,
                              std::vector<double> fallback, const Range& range) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be an array of numbers, not " + typeName(*n));
    bool size_ok = sizes.size() == 0;
    for (auto s : sizes) size_ok = size_ok || a->size() == s;
    if (!size_ok) {
      std::string expected;
      for (auto s : sizes) expected += (expected.empty() ? "" : " or ") + std::to_string(s);
      fail(key, "must have " + expected + " entries (got " + std::to_string(a->size()) + ")");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string path = qualified(key) + "[" + std::to_string(i) + "]";
      const double x = asNumber(*a->get(i), path);
      if (!range.contains(x))
        fail(a->get(i)->source(), path, "must be in " + range.text() + " (got " + text(x) + ")");
      out.push_back(x);
    }
    return out;
  }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback,
                       const Range& range) const {
    const auto v = numbers(key, {3}, {fallback.x(), fallback.y(), fallback.z()}, range);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  std::optional<Table> table(const std::string& key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(key, "must be a table, not " + typeName(*n));
    return Table(*n->as_table(), qualified(key), file_);
  }
  // An array of tables ([[key]] or key = [{...}, ...]).
  std::vector<Table> tables(const std::string& key) const {
    std::vector<Table> out;
    const toml::node* n = t_.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be an array of tables, not " + typeName(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node* e = a->get(i);
      const std::string path = qualified(key) + "[" + std::to_string(i) + "]";
      if (!e->is_table()) fail(e->source(), path, "must be a table, not " + typeName(*e));
      out.emplace_back(*e->as_table(), path, file_);
    }
    return out;
  }
  const Location& where() const { return t_.source(); }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

 private:
  double asNumber(const toml::node& n, const std::string& path) const {
    if (!n.is_number()) fail(n.source(), path, "must be a number, not " + typeName(n));
    if (n.is_integer()) {
      // Integers are int64 in TOML; a double holds them exactly only up to 2^53.
      const std::int64_t i = *n.value_exact<std::int64_t>();
      constexpr std::int64_t kExact = std::int64_t{1} << 53;
      if (i > kExact || i < -kExact)
        fail(n.source(), path,
             "integer out of range: must be within +-2^53 = 9007199254740992 (got " +
                 std::to_string(i) + ")");
      return static_cast<double>(i);
    }
    const double x = *n.value<double>();
    if (!std::isfinite(x)) fail(n.source(), path, "must be finite");
    return x;
  }
  static std::string typeName(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date or time";
    }
  }
  static std::string text(double x) {
    std::ostringstream s;
    s << std::setprecision(17) << x;
    std::string out = s.str();
    std::ostringstream shorter;
    shorter << x;  // the short form when it reads back the same
    // strtod, not stod: a subnormal reads back with ERANGE, which stod throws for.
    return std::strtod(shorter.str().c_str(), nullptr) == x ? shorter.str() : out;
  }

  const toml::table& t_;
  std::string path_;
  const std::string& file_;
};

Eigen::Matrix3d readInertia(const Table& t, const std::string& key, const Eigen::Matrix3d& dflt) {
  if (!t.has(key)) return dflt;
  // A scalar is the isotropic reading of Table 4; 3 values are principal moments; 6 add products.
  if (!t.isArray(key))
    return model::isotropicInertia(t.number(key, 1, positiveUpTo(kMaxInertia, "kg m^2")));
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  const auto v = t.numbers(key, {3, 6}, {}, closed(-kMaxInertia, kMaxInertia, "kg m^2"));
  I.diagonal() << v[0], v[1], v[2];
  if (v.size() == 6) {
    I(0, 1) = I(1, 0) = v[3];
    I(0, 2) = I(2, 0) = v[4];
    I(1, 2) = I(2, 1) = v[5];
  }
  return I;
}

// A vector already unit to the last few bits is kept as it is: normalising it again can move
// its last digit, and a resolved scenario (ScenarioWriter) must read back to the same numbers.
constexpr double kUnitNormSlack = 4 * std::numeric_limits<double>::epsilon();
Eigen::Vector3d normalizedOnce(const Eigen::Vector3d& v) {
  return std::abs(v.norm() - 1) <= kUnitNormSlack ? v : v.normalized();
}

// A joint axis: any direction, normalised; its norm must be far from 0 so the direction is sure.
Eigen::Vector3d readAxis(const Table& b) {
  const Eigen::Vector3d axis = b.vec3("axis", Eigen::Vector3d::UnitZ(), closed(-1e6, 1e6));
  if (axis.norm() == 0) b.fail("axis", "must not be the zero vector");
  if (!(axis.norm() >= 1e-6))
    b.fail("axis", "must have a norm of at least 1e-6 (got " + shortText(axis.norm()) + ")");
  return normalizedOnce(axis);
}

// The [[X.body]] array of a table: the base first, then each arm link.
model::ManipulatorParameters readBodies(const Table& sys) {
  const auto bodies = sys.tables("body");
  if (bodies.size() < 2)
    sys.fail(sys.where(), sys.qualified("body"),
             "needs the base and at least one arm link ([[system.body]] twice or more)");
  if (bodies.size() > kMaxArmLinks + 1)
    sys.fail(bodies[kMaxArmLinks + 1].where(), sys.qualified("body"),
             "at most " + std::to_string(kMaxArmLinks) + " arm links (got " +
                 std::to_string(bodies.size() - 1) + ")");
  const Range length = closed(-kMaxLength, kMaxLength, "m");
  model::ManipulatorParameters p;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Table& b = bodies[i];
    if (i == 0)
      b.allowOnly({"mass", "inertia", "R"});
    else
      b.allowOnly({"mass", "inertia", "L", "R", "axis"});
    model::BodyParameters body;
    body.mass = b.number("mass", body.mass, positiveUpTo(kMaxMass, "kg"));
    body.inertia = readInertia(b, "inertia", body.inertia);
    body.L = b.vec3("L", Eigen::Vector3d::Zero(), length);
    body.R = b.vec3("R", Eigen::Vector3d::Zero(), length);
    p.bodies.push_back(body);
    if (i > 0) p.joint_axes.push_back(readAxis(b));
    // Inertia must be that of a rigid body; the location is the inertia key, or the body.
    const std::string problem = model::inertiaProblem(body.inertia);
    if (!problem.empty()) b.fail("inertia", problem);
  }
  return p;
}

// The arm of a URDF file, its path relative to the scenario file. An embedded scenario's folder
// is assets/scenarios/ as shipped: a relative path "../robots/NAME.urdf" is the embedded robot
// of that name (so the same text works embedded and from the source tree), any other must be
// absolute. A mistake of the file as a whole is located at `urdf`; one inside it, in the file
// (at the path from the working folder).
model::ManipulatorParameters readUrdf(const Table& sys, std::optional<Scenario::SourceFile>& file) {
  const std::string given = sys.string("urdf", "");
  if (given.empty()) sys.fail("urdf", "must name a URDF file");
  if (given.find('\0') != std::string::npos)
    sys.fail("urdf", "a file name cannot hold a NUL character");
  UrdfArmLimits limits;
  limits.max_arm_links = kMaxArmLinks;
  limits.max_mass = kMaxMass;
  limits.max_inertia = kMaxInertia;
  limits.max_length = kMaxLength;
  std::filesystem::path path(given);
  if (path.is_relative() && sys.file().rfind("embedded:", 0) == 0) {
    const std::filesystem::path shipped = path.lexically_normal();
    const EmbeddedRobot* robot =
        shipped.parent_path() == "../robots" && shipped.extension() == ".urdf"
            ? embeddedRobot(shipped.stem().string())
            : nullptr;
    if (!robot) {
      std::string names;
      for (const auto& r : embeddedRobots())
        names += (names.empty() ? "" : ", ") + ("../robots/" + r.name + ".urdf");
      sys.fail("urdf", "an embedded scenario names a shipped robot (" + names +
                           ") or an absolute path (got \"" + given + "\")");
    }
    file = Scenario::SourceFile{"embedded:robots/" + robot->name + ".urdf", robot->text};
    return parseUrdfArm(robot->text, file->source, limits);
  }
  if (path.is_relative()) path = std::filesystem::path(sys.file()).parent_path() / path;
  try {
    // Read once: the text parsed is the text the report hashes.
    std::string text = readUrdfFile(path.string(), limits);
    model::ManipulatorParameters arm = parseUrdfArm(text, path.string(), limits);
    file = Scenario::SourceFile{path.lexically_normal().string(), std::move(text)};
    return arm;
  } catch (const ScenarioError& e) {
    if (e.line() > 0) throw;
    // The file as the scenario names it: where to look is the scenario's folder.
    sys.fail("urdf", given + ": " + e.detail());
  }
}

model::ManipulatorParameters readSystem(const Table& sys,
                                        std::optional<Scenario::SourceFile>& urdf) {
  sys.allowOnly({"body", "urdf"});
  if (!sys.has("urdf")) return readBodies(sys);
  if (sys.has("body"))
    sys.fail("urdf", "the arm is given twice: `urdf` and [[system.body]] together (keep one)");
  return readUrdf(sys, urdf);
}

sim::TorqueProfile readTorque(const Table& t) {
  t.allowOnly({"joint", "constant", "steps", "sinusoids"});
  sim::TorqueProfile p;
  p.constant = t.number("constant", 0, kAnyTorque);
  for (const Table& s : t.tables("steps")) {
    s.allowOnly({"value", "start"});
    p.steps.push_back({s.number("value", 0, kAnyTorque), s.number("start", 0, kTime)});
  }
  for (const Table& s : t.tables("sinusoids")) {
    s.allowOnly({"amplitude", "angular_frequency", "phase"});
    p.sinusoids.push_back({s.number("amplitude", 0, kAnyTorque),
                           s.number("angular_frequency", 1, closed(0, kMaxFrequency, "rad/s")),
                           s.number("phase", 0, kAnyAngle)});
  }
  return p;
}

control::Reference readReference(const Table& t) {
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
    for (const Table& h : t.tables("holds")) {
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
int readJoint(const Table& t, int n) {
  if (!t.has("joint")) t.fail(t.where(), t.path(), "needs `joint` (2 for the first arm joint)");
  const Range joints = closed(2, n + 1);
  const double j = t.number("joint", 0, closed(-1e300, 1e300));
  if (j != std::floor(j) || !joints.contains(j))
    t.fail("joint", "must be an active joint, 2 to " + std::to_string(n + 1));
  return static_cast<int>(j) - 2;
}

template <class Term>
control::RuleTable<Term> readRules(const Table& t, const std::string& key,
                                   const control::RuleTable<Term>& fallback, const char* symbols) {
  if (!t.has(key)) return fallback;
  const auto rows = t.strings(key, 7, {});
  control::RuleTable<Term> table{};
  for (int i = 0; i < 7; ++i) {
    if (rows[i].size() != 7)
      t.fail(key, "row " + std::to_string(i + 1) + " must have 7 rule symbols (got \"" + rows[i] +
                      "\")");
    for (int j = 0; j < 7; ++j) {
      const char* at = std::strchr(symbols, std::toupper(static_cast<unsigned char>(rows[i][j])));
      if (!at || !*at)
        t.fail(key, "row " + std::to_string(i + 1) + ": '" + rows[i].substr(j, 1) +
                        "' is not one of " + symbols);
      table[i][j] = static_cast<Term>(at - symbols);
    }
  }
  return table;
}

void readFuzzyInput(const Table& t, control::FuzzyInputParameters& p) {
  t.allowOnly({"centres", "sigma", "universe"});
  const Range value = closed(-kMaxGain, kMaxGain);
  const auto c =
      t.numbers("centres", {7}, std::vector<double>(p.centres.begin(), p.centres.end()), value);
  for (int k = 0; k < 7; ++k) {
    if (k > 0 && !(c[k] > c[k - 1])) t.fail("centres", "must be in increasing order");
    p.centres[k] = c[k];
  }
  p.sigma = t.number("sigma", p.sigma, positiveUpTo(kMaxGain));
  const auto u = t.numbers("universe", {2}, {p.universe_min, p.universe_max}, value);
  if (!(u[1] > u[0])) t.fail("universe", "must be [min, max] with min < max");
  p.universe_min = u[0];
  p.universe_max = u[1];
}

void readRanges(const Table& t, control::GainRanges& r) {
  t.allowOnly({"KP_min", "KP_max", "KD_min", "KD_max"});
  // K_D is inverted by the laws (dq_r = dq_d + K_D^-1 (...)): its range stays away from 0.
  r.KP_min = t.number("KP_min", r.KP_min, kGain);
  r.KP_max = t.number("KP_max", r.KP_max, positiveUpTo(kMaxGain));
  r.KD_min = t.number("KD_min", r.KD_min, closed(1e-6, kMaxGain));
  r.KD_max = t.number("KD_max", r.KD_max, closed(1e-6, kMaxGain));
  if (r.KP_max < r.KP_min) t.fail("KP_max", "must not be below KP_min");
  if (r.KD_max < r.KD_min) t.fail("KD_max", "must not be below KD_min");
}

// Normalised gains K'_p, K'_d and the fuzzy output levels live in [0, 1] (Section 4): K_P and K_D
// are then inside their ranges.
const Range kNormalised = closed(0, 1);
const Range kAlpha = closed(1e-3, 1e3);

void readFixedGains(const Table& t, control::FixedGainParameters& g) {
  t.allowOnly({"KPN", "KDN", "alpha"});
  g.normalized.KPN = t.number("KPN", g.normalized.KPN, kNormalised);
  g.normalized.KDN = t.number("KDN", g.normalized.KDN, kNormalised);
  g.normalized.alpha = t.number("alpha", g.normalized.alpha, kAlpha);
}

void readControl(const Table& t, Scenario& sc) {
  t.allowOnly({"mode", "rate", "k1", "k2", "delta", "robust_term", "gain_ranges", "fuzzy", "smpid",
               "pid", "ctc", "literal"});
  auto& c = sc.control;
  const std::string mode = t.string("mode", "continuous");
  if (mode == "sampled") {
    sc.sample_rate = t.number("rate", 1000.0, closed(1e-3, 1e6, "Hz"));
    if (sc.run.duration * *sc.sample_rate > kMaxSamples)
      t.fail("rate", "duration x rate must be at most 1e7 control samples (got " +
                         shortText(sc.run.duration * *sc.sample_rate) + ")");
  } else if (mode != "continuous") {
    t.fail("mode", "must be \"continuous\" or \"sampled\" (got \"" + mode + "\")");
  } else if (t.has("rate")) {
    t.fail("rate", "only applies with mode = \"sampled\"");
  }
  c.sliding_mode.k1 = t.number("k1", c.sliding_mode.k1, kGain);
  c.sliding_mode.k2 = t.number("k2", c.sliding_mode.k2, kGain);
  c.sliding_mode.delta = t.number("delta", c.sliding_mode.delta, closed(1e-9, 1e3));
  const std::string robust = t.string("robust_term", "sat");
  if (robust == "sat")
    c.sliding_mode.robust_term = control::RobustTerm::Saturation;
  else if (robust == "sgn")
    c.sliding_mode.robust_term = control::RobustTerm::Sign;
  else
    t.fail("robust_term", "must be \"sat\" or \"sgn\" (got \"" + robust + "\")");
  if (auto r = t.table("gain_ranges")) {
    readRanges(*r, c.fuzzy.ranges);
    c.smpid.ranges = c.pid.gains.ranges = c.fuzzy.ranges;
  }
  if (auto f = t.table("fuzzy")) {
    f->allowOnly({"error", "error_rate", "clamp_to_universe", "small", "big", "alpha_levels",
                  "KPN_rules", "KDN_rules", "alpha_rules"});
    if (auto e = f->table("error")) readFuzzyInput(*e, c.fuzzy.error);
    if (auto e = f->table("error_rate")) readFuzzyInput(*e, c.fuzzy.error_rate);
    c.fuzzy.clamp_to_universe = f->boolean("clamp_to_universe", c.fuzzy.clamp_to_universe);
    c.fuzzy.small = f->number("small", c.fuzzy.small, kNormalised);
    c.fuzzy.big = f->number("big", c.fuzzy.big, kNormalised);
    const auto a = f->numbers(
        "alpha_levels", {3},
        {c.fuzzy.alpha_levels[0], c.fuzzy.alpha_levels[1], c.fuzzy.alpha_levels[2]}, kAlpha);
    for (int k = 0; k < 3; ++k) c.fuzzy.alpha_levels[k] = a[k];
    c.fuzzy.KPN_rules = readRules(*f, "KPN_rules", c.fuzzy.KPN_rules, "SB");
    c.fuzzy.KDN_rules = readRules(*f, "KDN_rules", c.fuzzy.KDN_rules, "SB");
    c.fuzzy.alpha_rules = readRules(*f, "alpha_rules", c.fuzzy.alpha_rules, "123");
  }
  if (auto g = t.table("smpid")) readFixedGains(*g, c.smpid);
  if (auto g = t.table("pid")) readFixedGains(*g, c.pid.gains);
  if (auto g = t.table("ctc")) {
    g->allowOnly({"omega"});
    c.ctc.omega = g->number("omega", c.ctc.omega, positiveUpTo(kMaxFrequency, "rad/s"));
  }
  if (auto l = t.table("literal")) {
    l->allowOnly({"lambda1", "lambda2", "lambda3", "robust_sign"});
    const Range lambda = closed(-kMaxGain, kMaxGain);
    c.literal.lambda1 = l->number("lambda1", c.literal.lambda1, lambda);
    c.literal.lambda2 = l->number("lambda2", c.literal.lambda2, lambda);
    c.literal.lambda3 = l->number("lambda3", c.literal.lambda3, lambda);
    c.literal.robust_sign = l->number("robust_sign", c.literal.robust_sign, closed(-1, 1));
    if (c.literal.robust_sign != 1 && c.literal.robust_sign != -1)
      l->fail("robust_sign", "must be 1 or -1");
  }
  // A table none of the listed controllers reads is a warning (it does no harm, but the user
  // likely meant another controller).
  for (const control::ControlTable table : control::allControlTables()) {
    const std::string key = control::keyOf(table);
    if (!t.has(key)) continue;
    if (!control::anyReads(sc.controllers, table)) {
      const Location& at = t.node(key)->source();
      sc.warnings.push_back(
          sc.source + ":" + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column) +
          ": " + t.qualified(key) + ": has no effect: only " +
          control::joinedNames(control::readersOf(table)) + " read it, and none is listed");
    }
  }
}

// The controller's estimate: its own bodies, and/or scale factors on the masses and inertias
// ("mapping uncertainties" of the paper).
// The controller's model: its own bodies (as [[estimate.body]] or a URDF file, like [system]),
// else the system's, then scaled.
model::ManipulatorParameters readEstimate(const Table& t, const model::ManipulatorParameters& p,
                                          std::optional<Scenario::SourceFile>& urdf) {
  t.allowOnly({"body", "urdf", "base_mass_scale", "base_inertia_scale", "link_mass_scale",
               "link_inertia_scale"});
  if (t.has("urdf") && t.has("body"))
    t.fail("urdf", "the model is given twice: `urdf` and [[estimate.body]] together (keep one)");
  model::ManipulatorParameters e = t.has("urdf")   ? readUrdf(t, urdf)
                                   : t.has("body") ? readBodies(t)
                                                   : p;
  if (e.armLinkCount() != p.armLinkCount())
    t.fail(t.has("urdf") ? "urdf" : "body", "must have as many arm links as the system (" +
                                                std::to_string(p.armLinkCount()) + ", got " +
                                                std::to_string(e.armLinkCount()) + ")");
  const Range scale = closed(1e-3, 1e3);
  const double bm = t.number("base_mass_scale", 1, scale),
               bi = t.number("base_inertia_scale", 1, scale),
               lm = t.number("link_mass_scale", 1, scale),
               li = t.number("link_inertia_scale", 1, scale);
  for (std::size_t i = 0; i < e.bodies.size(); ++i) {
    e.bodies[i].mass *= i == 0 ? bm : lm;
    e.bodies[i].inertia *= i == 0 ? bi : li;
  }
  return e;
}

// The run's length and grid, the integrator and its limits.
void readRun(const Table& top, sim::RunSettings& run) {
  run.duration = top.number("duration", run.duration, positiveUpTo(kMaxTime, "s"));
  run.output_interval =
      top.number("output_interval", run.output_interval, closed(1e-6, kMaxTime, "s"));
  if (run.output_interval > run.duration)
    top.fail("output_interval", "must not exceed the duration");
  if (run.duration / run.output_interval > kMaxRows)
    top.fail("output_interval", "gives " + shortText(run.duration / run.output_interval) +
                                    " output rows: at most 1e6 (duration / output_interval)");
  auto integ = top.table("integrator");
  if (!integ) return;
  integ->allowOnly({"method", "accuracy", "constraint_tolerance", "max_step", "max_steps",
                    "interpolate_output"});
  const std::string method = integ->string("method", sim::toString(run.integrator.method));
  if (!sim::parseIntegratorMethod(method, run.integrator.method))
    integ->fail("method", "must be one of rk-merson, rk-feldberg, rk3, cpodes, verlet (got \"" +
                              method + "\")");
  // Tighter than 1e-14 is below what double precision can deliver; looser than 1e-2 is no
  // solution at all (and Simbody asserts on accuracies near 1).
  const Range accuracy = {1e-14, 1e-2, true, false};
  run.integrator.accuracy = integ->number("accuracy", run.integrator.accuracy, accuracy);
  run.integrator.constraint_tolerance =
      integ->number("constraint_tolerance", run.integrator.constraint_tolerance, accuracy);
  run.integrator.max_step =
      integ->number("max_step", run.integrator.max_step, closed(0, run.duration, "s"));
  if (run.integrator.max_step > 0 && run.duration / run.integrator.max_step > 1e8)
    integ->fail("max_step", "would take over 1e8 steps (duration / max_step)");
  run.integrator.max_steps = integ->integer("max_steps", run.integrator.max_steps, closed(1, 1e8));
  run.integrator.interpolate_output =
      integ->boolean("interpolate_output", run.integrator.interpolate_output);
}

void readInitial(const Table& init, int n, plant::InitialConditions& ic) {
  init.allowOnly({"q", "dq", "base_attitude", "base_angular_velocity"});
  const auto size = static_cast<std::size_t>(n);
  const auto q = init.numbers("q", {size}, std::vector<double>(size, 0.0), kAnyAngle);
  const auto dq = init.numbers("dq", {size}, std::vector<double>(size, 0.0), kAnyRate);
  ic.q = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
  ic.dq = Eigen::Map<const Eigen::VectorXd>(dq.data(), n);
  const auto a = init.numbers("base_attitude", {4}, {1, 0, 0, 0}, closed(-2, 2));
  const Eigen::Quaterniond qa(a[0], a[1], a[2], a[3]);
  // A unit quaternion, up to the rounding of its printed digits.
  if (!(std::abs(qa.norm() - 1) <= 1e-6))
    init.fail("base_attitude",
              "must be a unit quaternion [w, x, y, z] (norm within 1e-6 of 1; got norm " +
                  shortText(qa.norm()) + ")");
  ic.base_attitude = std::abs(qa.norm() - 1) <= kUnitNormSlack ? qa : qa.normalized();
  ic.base_angular_velocity = init.vec3("base_angular_velocity", Eigen::Vector3d::Zero(), kAnyRate);
}

void readControllers(const Table& top, Scenario& sc) {
  if (!top.has("controllers")) return;  // the default, open loop
  const std::vector<std::string> names = top.strings("controllers", 0, {});
  if (names.empty()) top.fail("controllers", "must name at least one controller");
  sc.controllers.clear();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Location& at = top.node("controllers")->as_array()->get(i)->source();
    const std::optional<control::ControllerKind> kind = control::controllerKindNamed(names[i]);
    if (!kind)
      top.fail(at, "controllers[" + std::to_string(i) + "]",
               "unknown controller \"" + names[i] +
                   "\" (known: " + control::joinedNames(control::allControllerKinds()) + ")");
    if (std::find(sc.controllers.begin(), sc.controllers.end(), *kind) != sc.controllers.end())
      top.fail(at, "controllers[" + std::to_string(i) + "]",
               "\"" + names[i] + "\" is listed twice");
    sc.controllers.push_back(*kind);
  }
}

// [report]: which runs get the per-run figures, and the frames' camera.
void readReportSettings(const Table& t, Scenario& sc) {
  t.allowOnly({"figures_for", "view"});
  if (t.has("figures_for")) {
    const auto names = t.strings("figures_for", 0, {});
    auto& only = sc.report.figures_for.emplace();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto kind = control::controllerKindNamed(names[i]);
      if (!kind ||
          std::find(sc.controllers.begin(), sc.controllers.end(), *kind) == sc.controllers.end())
        t.fail(t.node("figures_for")->as_array()->get(i)->source(),
               t.qualified("figures_for") + "[" + std::to_string(i) + "]",
               "\"" + names[i] + "\" is not one of the scenario's `controllers`");
      only.push_back(*kind);
    }
  }
  if (t.isArray("view")) {
    const auto v = t.numbers("view", {2}, {}, closed(-360, 360, "deg"));
    if (!(std::abs(v[1]) <= 90))
      t.fail("view", "elevation (the second number) must be in [-90, 90] deg");
    sc.report.view = "angles";
    sc.report.view_azimuth_deg = v[0];
    sc.report.view_elevation_deg = v[1];
  } else {
    const std::string view = t.string("view", sc.report.view);
    if (view != "auto" && view != "top" && view != "front" && view != "side" && view != "iso")
      t.fail("view",
             "must be \"auto\", \"top\", \"front\", \"side\", \"iso\" or [azimuth, "
             "elevation] in degrees (got \"" +
                 view + "\")");
    sc.report.view = view;
  }
}

// [sweep]: how many plants `spacearm sweep` draws, how far from the controller's model, which
// parameters and from which seed.
SweepSettings readSweepSettings(const Table& t) {
  t.allowOnly({"runs", "spread", "seed", "parameters", "distribution"});
  SweepSettings s;
  s.runs = t.integer("runs", s.runs, closed(1, static_cast<double>(kMaxSweepRuns)));
  s.spread = t.number("spread", s.spread, closed(0, kMaxSweepSpread));
  // Any TOML integer within +-2^53 reads (asNumber); a seed is one of the non-negative ones.
  const long seed = t.integer("seed", static_cast<long>(s.seed), closed(-1e300, 1e300));
  if (seed < 0)
    t.fail("seed", "must be a whole number from 0 to 2^53 = 9007199254740992 (got " +
                       std::to_string(seed) + ")");
  s.seed = static_cast<std::uint64_t>(seed);
  if (t.has("parameters")) {
    const auto names = t.strings("parameters", 0, {});
    if (names.empty()) t.fail("parameters", "must name at least one of mass, inertia, length");
    std::vector<std::string> chosen;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto& known = sweepParameterNames();
      const Location& at = t.node("parameters")->as_array()->get(i)->source();
      const std::string key = t.qualified("parameters") + "[" + std::to_string(i) + "]";
      if (std::find(known.begin(), known.end(), names[i]) == known.end())
        t.fail(at, key, "unknown parameter \"" + names[i] + "\" (known: mass, inertia, length)");
      if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i)
        t.fail(at, key, "\"" + names[i] + "\" is listed twice");
    }
    // Kept in the one order of sweepParameterNames(): the same set is the same sweep.
    for (const auto& n : sweepParameterNames())
      if (std::find(names.begin(), names.end(), n) != names.end()) chosen.push_back(n);
    s.parameters = chosen;
  }
  s.distribution = t.string("distribution", s.distribution);
  const auto& kinds = sweepDistributionNames();
  if (std::find(kinds.begin(), kinds.end(), s.distribution) == kinds.end())
    t.fail("distribution",
           "must be \"uniform\" or \"normal\" (got \"" + s.distribution + "\")");
  return s;
}

// Keys that only one kind of run reads are errors in a scenario without that kind of run:
// prescribed torques need the open-loop run, references and the rest need a controller.
void checkModeKeys(const Table& top, const Scenario& sc) {
  const bool open_loop = std::find(sc.controllers.begin(), sc.controllers.end(),
                                   control::ControllerKind::OpenLoop) != sc.controllers.end();
  const bool closed_loop = sc.controllers.size() > (open_loop ? 1u : 0u);
  if (!open_loop && top.has("torque"))
    top.fail("torque",
             "prescribed torques only drive the \"open-loop\" run, which `controllers` does not "
             "list (add \"open-loop\" to it, or remove [[torque]])");
  if (!closed_loop)
    for (const char* key : {"reference", "disturbance", "control", "estimate", "sweep"})
      if (top.has(key))
        top.fail(key, std::string("only applies to closed-loop runs, and `controllers` lists "
                                  "none (e.g. controllers = [\"fsmpid\"])"));
}

// The case's name (checked to be a safe folder name), where it is set, and its description.
void readIdentity(const Table& top, Scenario& sc) {
  sc.name = top.string("name", "");
  if (const toml::node* n = top.node("name")) {
    sc.name_line = static_cast<int>(n->source().begin.line);
    sc.name_column = static_cast<int>(n->source().begin.column);
    if (const auto problem = caseNameProblem(sc.name)) top.fail("name", *problem);
  }
  sc.description = top.string("description", "");
}

plant::PlantKind readPlantKind(const Table& top) {
  const std::string plant = top.string("plant", "free-floating");
  if (plant == "free-floating") return plant::PlantKind::FreeFloating;
  if (plant != "dem")
    top.fail("plant", "must be \"free-floating\" or \"dem\" (got \"" + plant + "\")");
  return plant::PlantKind::Dem;
}

// One entry per active joint from an array of tables with a `joint` key ([[torque]],
// [[reference]]): each joint at most once, the others keep `fallback`.
template <class Entry, class ReadEntry>
std::vector<Entry> readPerJoint(const Table& top, const std::string& key, int n, Entry fallback,
                                ReadEntry read) {
  std::vector<Entry> out(n, fallback);
  std::vector<bool> seen(n, false);
  for (const Table& t : top.tables(key)) {
    const int k = readJoint(t, n);
    if (seen[k]) t.fail("joint", "joint " + model::jointLabel(k) + " is given twice");
    seen[k] = true;
    out[k] = read(t);
  }
  return out;
}

// [[disturbance]]: any number of steps per joint.
std::vector<std::vector<sim::TorqueStep>> readDisturbances(const Table& top, int n) {
  std::vector<std::vector<sim::TorqueStep>> out(n);
  for (const Table& t : top.tables("disturbance")) {
    t.allowOnly({"joint", "start", "value"});
    const int k = readJoint(t, n);
    out[k].push_back({t.number("value", 0, kAnyTorque), t.number("start", 0, kTime)});
  }
  return out;
}

Scenario readScenario(const toml::table& root, const std::string& file) {
  const Table top(root, "", file);
  top.allowOnly({"name", "description", "plant", "duration", "output_interval", "integrator",
                 "system", "initial", "torque", "controllers", "reference", "disturbance",
                 "control", "estimate", "report", "sweep"});
  Scenario sc;
  sc.source = file;
  readIdentity(top, sc);
  sc.plant = readPlantKind(top);
  readRun(top, sc.run);
  // The system first: the number of its joints sizes everything per joint below.
  if (auto sys = top.table("system")) sc.system = readSystem(*sys, sc.urdf);
  const int n = sc.system.armLinkCount();
  if (auto init = top.table("initial")) readInitial(*init, n, sc.initial);
  readControllers(top, sc);
  checkModeKeys(top, sc);
  sc.torques = readPerJoint(top, "torque", n, sim::TorqueProfile{}, readTorque);
  sc.references =
      readPerJoint(top, "reference", n, control::Reference(control::StepReference{0.0, 0.0, 0.0}),
                   readReference);
  sc.disturbances = readDisturbances(top, n);
  if (auto c = top.table("control")) readControl(*c, sc);
  if (auto e = top.table("estimate")) sc.estimate = readEstimate(*e, sc.system, sc.estimate_urdf);
  if (auto r = top.table("report")) readReportSettings(*r, sc);
  if (auto s = top.table("sweep")) sc.sweep = readSweepSettings(*s);
  return sc;
}

}  // namespace

Scenario parseScenario(std::string_view text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(source_name, static_cast<int>(e.source().begin.line),
                        static_cast<int>(e.source().begin.column), "",
                        std::string(e.description()));
  }
  Scenario sc = readScenario(root, source_name);
  if (sc.name.empty()) sc.name = caseNameFromFile(source_name);
  return sc;
}

Scenario loadScenarioFile(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw ScenarioError(path, 0, 0, "", "no such file");
  if (std::filesystem::is_directory(status))
    throw ScenarioError(path, 0, 0, "", "is a directory, not a scenario file");
  if (!std::filesystem::is_regular_file(status))
    throw ScenarioError(path, 0, 0, "", "is not a regular file");
  if (std::filesystem::file_size(path, ec) > (1u << 20))
    throw ScenarioError(path, 0, 0, "", "is over 1 MiB: not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot be read (permission denied?)");
  std::ostringstream s;
  s << in.rdbuf();
  return parseScenario(s.str(), path);
}

}  // namespace spacearm::scenario
