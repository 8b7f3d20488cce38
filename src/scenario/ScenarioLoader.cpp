// The TOML schema of a scenario file, read field by field with located errors.
#include "scenario/ScenarioLoader.h"

#include <toml++/toml.h>
#include <cmath>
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

model::ManipulatorParameters readSystem(const Table& sys) {
  sys.allowOnly({"body"});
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

Scenario readScenario(const toml::table& root, const std::string& file) {
  const Table top(root, "", file);
  top.allowOnly({"name", "description", "plant", "duration", "output_interval", "integrator",
                 "system", "initial", "torque"});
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
    integ->allowOnly({"method", "accuracy", "constraint_tolerance", "max_step"});
    const std::string method = integ->string("method", sim::toString(sc.run.integrator.method));
    if (!sim::parseIntegratorMethod(method, sc.run.integrator.method))
      integ->fail("method", "must be one of rk-merson, rk-feldberg, rk3, cpodes, verlet (got \"" +
                                method + "\")");
    sc.run.integrator.accuracy = integ->positive("accuracy", sc.run.integrator.accuracy);
    sc.run.integrator.constraint_tolerance =
        integ->positive("constraint_tolerance", sc.run.integrator.constraint_tolerance);
    sc.run.integrator.max_step = integ->nonNegative("max_step", sc.run.integrator.max_step);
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
    if (!t.has("joint")) t.fail(t.where(), t.path(), "needs `joint` (2 for the first arm joint)");
    const double j = t.number("joint", 0);
    if (j != std::floor(j) || j < 2 || j > n + 1)
      t.fail("joint", "must be an active joint, 2 to " + std::to_string(n + 1));
    const int k = static_cast<int>(j) - 2;
    if (seen[k]) t.fail("joint", "joint " + std::to_string(k + 2) + " is given twice");
    seen[k] = true;
    sc.torques[k] = readTorque(t);
  }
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
