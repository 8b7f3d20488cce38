// The TOML schema of a scenario file, read field by field with located errors.
#include "scenario/ScenarioLoader.h"

#include <toml++/toml.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace spacearm::scenario {

namespace {

using Location = toml::source_region;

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

  double number(const std::string& key, double fallback) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    return asNumber(*n, qualified(key));
  }
  double positive(const std::string& key, double fallback) const {
    const double x = number(key, fallback);
    if (!(x > 0)) fail(key, "must be positive (got " + text(x) + ")");
    return x;
  }
  double nonNegative(const std::string& key, double fallback) const {
    const double x = number(key, fallback);
    if (!(x >= 0)) fail(key, "must not be negative (got " + text(x) + ")");
    return x;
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
                              std::vector<double> fallback) const {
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
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(asNumber(*a->get(i), qualified(key) + "[" + std::to_string(i) + "]"));
    return out;
  }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) const {
    const auto v = numbers(key, {3}, {fallback.x(), fallback.y(), fallback.z()});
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

 private:
  double asNumber(const toml::node& n, const std::string& path) const {
    if (!n.is_number()) fail(n.source(), path, "must be a number, not " + typeName(n));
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
    s << x;
    return s.str();
  }

  const toml::table& t_;
  std::string path_;
  const std::string& file_;
};

Eigen::Matrix3d readInertia(const Table& t, const std::string& key, const Eigen::Matrix3d& dflt) {
  if (!t.has(key)) return dflt;
  // A scalar is the isotropic reading of Table 4; 3 values are principal moments; 6 add products.
  if (!t.isArray(key)) return model::isotropicInertia(t.positive(key, 1));
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  const auto v = t.numbers(key, {3, 6}, {});
  I.diagonal() << v[0], v[1], v[2];
  if (v.size() == 6) {
    I(0, 1) = I(1, 0) = v[3];
    I(0, 2) = I(2, 0) = v[4];
    I(1, 2) = I(2, 1) = v[5];
  }
  return I;
}

// The [[X.body]] array of a table: the base first, then each arm link.
model::ManipulatorParameters readBodies(const Table& sys) {
  const auto bodies = sys.tables("body");
  if (bodies.size() < 2)
    sys.fail(sys.where(), sys.qualified("body"),
             "needs the base and at least one arm link ([[system.body]] twice or more)");
  model::ManipulatorParameters p;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Table& b = bodies[i];
    if (i == 0)
      b.allowOnly({"mass", "inertia", "R"});
    else
      b.allowOnly({"mass", "inertia", "L", "R", "axis"});
    model::BodyParameters body;
    body.mass = b.positive("mass", body.mass);
    body.inertia = readInertia(b, "inertia", body.inertia);
    body.L = b.vec3("L", Eigen::Vector3d::Zero());
    body.R = b.vec3("R", Eigen::Vector3d::Zero());
    p.bodies.push_back(body);
    if (i > 0) {
      const Eigen::Vector3d axis = b.vec3("axis", Eigen::Vector3d::UnitZ());
      if (!(axis.norm() > 1e-12)) b.fail("axis", "must not be the zero vector");
      p.joint_axes.push_back(axis.normalized());
    }
    // Inertia must be that of a rigid body; the location is the inertia key, or the body.
    model::ManipulatorParameters one;
    one.bodies = {body, body};
    one.joint_axes = {Eigen::Vector3d::UnitZ()};
    for (const std::string& problem : model::validate(one))
      if (problem.find("inertia") != std::string::npos)
        b.fail("inertia", problem.substr(problem.find(':') + 2));
  }
  return p;
}

model::ManipulatorParameters readSystem(const Table& sys) {
  sys.allowOnly({"body"});
  return readBodies(sys);
}

sim::TorqueProfile readTorque(const Table& t) {
  t.allowOnly({"joint", "constant", "steps", "sinusoids"});
  sim::TorqueProfile p;
  p.constant = t.number("constant", 0);
  for (const Table& s : t.tables("steps")) {
    s.allowOnly({"value", "start"});
    p.steps.push_back({s.number("value", 0), s.nonNegative("start", 0)});
  }
  for (const Table& s : t.tables("sinusoids")) {
    s.allowOnly({"amplitude", "angular_frequency", "phase"});
    p.sinusoids.push_back(
        {s.number("amplitude", 0), s.number("angular_frequency", 1), s.number("phase", 0)});
  }
  return p;
}

control::Reference readReference(const Table& t) {
  const std::string kind = t.string("kind", "step");
  if (kind == "step") {
    t.allowOnly({"joint", "kind", "value", "time", "initial"});
    control::StepReference r;
    return control::StepReference{t.number("value", r.value), t.nonNegative("time", r.time),
                                  t.number("initial", r.initial)};
  }
  if (kind == "pulse") {
    t.allowOnly({"joint", "kind", "start", "end", "amplitude"});
    control::PulseReference r;
    r.start = t.nonNegative("start", r.start);
    r.end = t.number("end", r.end);
    if (!(r.end > r.start)) t.fail("end", "must be after start");
    r.amplitude = t.number("amplitude", r.amplitude);
    return r;
  }
  if (kind == "sinusoid") {
    t.allowOnly({"joint", "kind", "amplitude", "angular_frequency", "phase", "offset"});
    control::SinusoidReference r;
    return control::SinusoidReference{t.number("amplitude", r.amplitude),
                                      t.number("angular_frequency", r.omega),
                                      t.number("phase", r.phase), t.number("offset", r.offset)};
  }
  if (kind == "piecewise") {
    t.allowOnly({"joint", "kind", "initial", "holds"});
    control::PiecewiseConstantReference r;
    r.initial = t.number("initial", 0);
    double previous = 0;
    for (const Table& h : t.tables("holds")) {
      h.allowOnly({"time", "value"});
      const double time = h.nonNegative("time", 0);
      if (time < previous) h.fail("time", "must not be before the previous hold");
      previous = time;
      r.holds.push_back({time, h.number("value", 0)});
    }
    return r;
  }
  t.fail("kind", "must be step, pulse, sinusoid or piecewise (got \"" + kind + "\")");
}

// Which active joint a [[reference]], [[torque]] or [[disturbance]] is for (index from 0).
int readJoint(const Table& t, int n) {
  if (!t.has("joint")) t.fail(t.where(), t.path(), "needs `joint` (2 for the first arm joint)");
  const double j = t.number("joint", 0);
  if (j != std::floor(j) || j < 2 || j > n + 1)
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
  const auto c = t.numbers("centres", {7}, std::vector<double>(p.centres.begin(), p.centres.end()));
  for (int k = 0; k < 7; ++k) p.centres[k] = c[k];
  p.sigma = t.positive("sigma", p.sigma);
  const auto u = t.numbers("universe", {2}, {p.universe_min, p.universe_max});
  if (!(u[1] > u[0])) t.fail("universe", "must be [min, max] with min < max");
  p.universe_min = u[0];
  p.universe_max = u[1];
}

void readRanges(const Table& t, control::GainRanges& r) {
  t.allowOnly({"KP_min", "KP_max", "KD_min", "KD_max"});
  r.KP_min = t.nonNegative("KP_min", r.KP_min);
  r.KP_max = t.positive("KP_max", r.KP_max);
  r.KD_min = t.positive("KD_min", r.KD_min);
  r.KD_max = t.positive("KD_max", r.KD_max);
  if (r.KP_max < r.KP_min) t.fail("KP_max", "must not be below KP_min");
  if (r.KD_max < r.KD_min) t.fail("KD_max", "must not be below KD_min");
}

void readFixedGains(const Table& t, control::FixedGainParameters& g) {
  t.allowOnly({"KPN", "KDN", "alpha"});
  g.normalized.KPN = t.number("KPN", g.normalized.KPN);
  g.normalized.KDN = t.number("KDN", g.normalized.KDN);
  g.normalized.alpha = t.positive("alpha", g.normalized.alpha);
}

void readControl(const Table& t, Scenario& sc) {
  t.allowOnly({"mode", "rate", "k1", "k2", "delta", "robust_term", "gain_ranges", "fuzzy", "smpid",
               "pid", "ctc", "literal"});
  auto& c = sc.control;
  const std::string mode = t.string("mode", "continuous");
  if (mode == "sampled")
    sc.sample_rate = t.positive("rate", 1000.0);
  else if (mode != "continuous")
    t.fail("mode", "must be \"continuous\" or \"sampled\" (got \"" + mode + "\")");
  else if (t.has("rate"))
    t.fail("rate", "only applies with mode = \"sampled\"");
  c.sliding_mode.k1 = t.nonNegative("k1", c.sliding_mode.k1);
  c.sliding_mode.k2 = t.nonNegative("k2", c.sliding_mode.k2);
  c.sliding_mode.delta = t.positive("delta", c.sliding_mode.delta);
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
    c.fuzzy.small = f->number("small", c.fuzzy.small);
    c.fuzzy.big = f->number("big", c.fuzzy.big);
    const auto a =
        f->numbers("alpha_levels", {3},
                   {c.fuzzy.alpha_levels[0], c.fuzzy.alpha_levels[1], c.fuzzy.alpha_levels[2]});
    for (int k = 0; k < 3; ++k) {
      if (!(a[k] > 0)) f->fail("alpha_levels", "must be positive");
      c.fuzzy.alpha_levels[k] = a[k];
    }
    c.fuzzy.KPN_rules = readRules(*f, "KPN_rules", c.fuzzy.KPN_rules, "SB");
    c.fuzzy.KDN_rules = readRules(*f, "KDN_rules", c.fuzzy.KDN_rules, "SB");
    c.fuzzy.alpha_rules = readRules(*f, "alpha_rules", c.fuzzy.alpha_rules, "123");
  }
  if (auto g = t.table("smpid")) readFixedGains(*g, c.smpid);
  if (auto g = t.table("pid")) readFixedGains(*g, c.pid.gains);
  if (auto g = t.table("ctc")) {
    g->allowOnly({"omega"});
    c.ctc.omega = g->positive("omega", c.ctc.omega);
  }
  if (auto l = t.table("literal")) {
    l->allowOnly({"lambda1", "lambda2", "lambda3", "robust_sign"});
    c.literal.lambda1 = l->number("lambda1", c.literal.lambda1);
    c.literal.lambda2 = l->number("lambda2", c.literal.lambda2);
    c.literal.lambda3 = l->number("lambda3", c.literal.lambda3);
    c.literal.robust_sign = l->number("robust_sign", c.literal.robust_sign);
  }
}

// The controller's estimate: its own bodies, and/or scale factors on the masses and inertias
// ("mapping uncertainties" of the paper).
model::ManipulatorParameters readEstimate(const Table& t, const model::ManipulatorParameters& p) {
  t.allowOnly(
      {"body", "base_mass_scale", "base_inertia_scale", "link_mass_scale", "link_inertia_scale"});
  model::ManipulatorParameters e = t.has("body") ? readBodies(t) : p;
  if (e.armLinkCount() != p.armLinkCount())
    t.fail("body",
           "must have as many arm links as the system (" + std::to_string(p.armLinkCount()) + ")");
  const double bm = t.positive("base_mass_scale", 1), bi = t.positive("base_inertia_scale", 1),
               lm = t.positive("link_mass_scale", 1), li = t.positive("link_inertia_scale", 1);
  for (std::size_t i = 0; i < e.bodies.size(); ++i) {
    e.bodies[i].mass *= i == 0 ? bm : lm;
    e.bodies[i].inertia *= i == 0 ? bi : li;
  }
  return e;
}

Scenario readScenario(const toml::table& root, const std::string& file) {
  const Table top(root, "", file);
  top.allowOnly({"name", "description", "plant", "duration", "output_interval", "integrator",
                 "system", "initial", "torque", "controllers", "reference", "disturbance",
                 "control", "estimate"});
  Scenario sc;
  sc.source = file;
  sc.name = top.string("name", "");
  sc.description = top.string("description", "");

  const std::string plant = top.string("plant", "free-floating");
  if (plant == "free-floating")
    sc.plant = plant::PlantKind::FreeFloating;
  else if (plant == "dem")
    sc.plant = plant::PlantKind::Dem;
  else
    top.fail("plant", "must be \"free-floating\" or \"dem\" (got \"" + plant + "\")");

  sc.run.duration = top.positive("duration", sc.run.duration);
  sc.run.output_interval = top.positive("output_interval", sc.run.output_interval);
  if (sc.run.output_interval > sc.run.duration)
    top.fail("output_interval", "must not exceed the duration");

  if (auto integ = top.table("integrator")) {
    integ->allowOnly(
        {"method", "accuracy", "constraint_tolerance", "max_step", "interpolate_output"});
    const std::string method = integ->string("method", sim::toString(sc.run.integrator.method));
    if (!sim::parseIntegratorMethod(method, sc.run.integrator.method))
      integ->fail("method", "must be one of rk-merson, rk-feldberg, rk3, cpodes, verlet (got \"" +
                                method + "\")");
    sc.run.integrator.accuracy = integ->positive("accuracy", sc.run.integrator.accuracy);
    sc.run.integrator.constraint_tolerance =
        integ->positive("constraint_tolerance", sc.run.integrator.constraint_tolerance);
    sc.run.integrator.max_step = integ->nonNegative("max_step", sc.run.integrator.max_step);
    sc.run.integrator.interpolate_output =
        integ->boolean("interpolate_output", sc.run.integrator.interpolate_output);
  }

  if (auto sys = top.table("system")) sc.system = readSystem(*sys);
  const int n = sc.system.armLinkCount();

  if (auto init = top.table("initial")) {
    init->allowOnly({"q", "dq", "base_attitude", "base_angular_velocity"});
    const auto size = static_cast<std::size_t>(n);
    const auto q = init->numbers("q", {size}, std::vector<double>(size, 0.0));
    const auto dq = init->numbers("dq", {size}, std::vector<double>(size, 0.0));
    sc.initial.q = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
    sc.initial.dq = Eigen::Map<const Eigen::VectorXd>(dq.data(), n);
    const auto a = init->numbers("base_attitude", {4}, {1, 0, 0, 0});
    const Eigen::Quaterniond qa(a[0], a[1], a[2], a[3]);
    if (!(qa.norm() > 1e-12))
      init->fail("base_attitude", "must be a non-zero quaternion [w, x, y, z]");
    sc.initial.base_attitude = qa.normalized();
    sc.initial.base_angular_velocity = init->vec3("base_angular_velocity", Eigen::Vector3d::Zero());
  }

  sc.torques.assign(n, sim::TorqueProfile{});
  std::vector<bool> seen(n, false);
  for (const Table& t : top.tables("torque")) {
    const int k = readJoint(t, n);
    if (seen[k]) t.fail("joint", "joint " + std::to_string(k + 2) + " is given twice");
    seen[k] = true;
    sc.torques[k] = readTorque(t);
  }

  sc.controllers = top.strings("controllers", 0, sc.controllers);
  if (sc.controllers.empty()) top.fail("controllers", "must name at least one controller");
  std::vector<std::string> known = control::controllerKinds();
  known.push_back("open-loop");
  for (std::size_t i = 0; i < sc.controllers.size(); ++i)
    if (std::find(known.begin(), known.end(), sc.controllers[i]) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      top.fail(top.node("controllers")->as_array()->get(i)->source(),
               "controllers[" + std::to_string(i) + "]",
               "unknown controller \"" + sc.controllers[i] + "\" (known: " + list + ")");
    }

  sc.references.assign(n, control::StepReference{0.0, 0.0, 0.0});
  std::fill(seen.begin(), seen.end(), false);
  for (const Table& t : top.tables("reference")) {
    const int k = readJoint(t, n);
    if (seen[k]) t.fail("joint", "joint " + std::to_string(k + 2) + " is given twice");
    seen[k] = true;
    sc.references[k] = readReference(t);
  }
  sc.disturbances.assign(n, {});
  for (const Table& t : top.tables("disturbance")) {
    t.allowOnly({"joint", "start", "value"});
    const int k = readJoint(t, n);
    sc.disturbances[k].push_back({t.number("value", 0), t.nonNegative("start", 0)});
  }
  if (auto c = top.table("control")) readControl(*c, sc);
  if (auto e = top.table("estimate")) sc.estimate = readEstimate(*e, sc.system);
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
  if (sc.name.empty()) {
    std::string stem = source_name.substr(source_name.find_last_of("/:") + 1);
    if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".toml") stem.resize(stem.size() - 5);
    sc.name = stem;
  }
  return sc;
}

Scenario loadScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parseScenario(s.str(), path);
}

}  // namespace spacearm::scenario
