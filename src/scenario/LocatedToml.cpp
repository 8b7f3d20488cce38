// The checked readers of a TOML table: each names, on a mistake, where it is and what was given.
#include "scenario/LocatedToml.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "base/JoinedText.h"

namespace spacearm::scenario {

namespace {

std::string typeName(const toml::node& n) {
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

// A given number in a message: short when the short form reads back the same, else exact.
std::string exactText(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  std::string out = s.str();
  std::ostringstream shorter;
  shorter << x;
  // strtod, not stod: a subnormal reads back with ERANGE, which stod throws for.
  return std::strtod(shorter.str().c_str(), nullptr) == x ? shorter.str() : out;
}

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

}  // namespace

std::string NumberRange::text() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%c%g, %g%c%s%s", lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']',
                *unit ? " " : "", unit);
  return buf;
}

std::string shortText(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

void LocatedTable::fail(const Location& where, const std::string& key,
                        const std::string& what) const {
  throw ScenarioError(file_, static_cast<int>(where.begin.line),
                      static_cast<int>(where.begin.column), key, what);
}

void LocatedTable::fail(const std::string& key, const std::string& what) const {
  const toml::node* n = t_.get(key);
  fail(n ? n->source() : t_.source(), qualified(key), what);
}

void LocatedTable::allowOnly(std::initializer_list<std::string_view> known) const {
  for (auto&& [k, v] : t_) {
    bool ok = false;
    for (auto name : known) ok = ok || k.str() == name;
    if (!ok) fail(k.source(), qualified(std::string(k.str())), "unknown key");
  }
}

double LocatedTable::number(const std::string& key, double fallback,
                            const NumberRange& range) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  const double x = asNumber(*n, qualified(key));
  if (!range.contains(x)) fail(key, "must be in " + range.text() + " (got " + exactText(x) + ")");
  return x;
}

long LocatedTable::integer(const std::string& key, long fallback, const NumberRange& range) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  const double x = number(key, static_cast<double>(fallback), range);
  if (x != std::floor(x)) fail(key, "must be a whole number (got " + exactText(x) + ")");
  return static_cast<long>(x);
}

bool LocatedTable::boolean(const std::string& key, bool fallback) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "must be true or false, not " + typeName(*n));
  return *n->value<bool>();
}

std::vector<std::string> LocatedTable::strings(const std::string& key, std::size_t size,
                                               std::vector<std::string> fallback) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of strings, not " + typeName(*n));
  if (size && a->size() != size)
    fail(key,
         "must have " + std::to_string(size) + " entries (got " + std::to_string(a->size()) + ")");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node* e = a->get(i);
    if (!e->is_string())
      fail(e->source(), indexed(qualified(key), i), "must be a string, not " + typeName(*e));
    out.emplace_back(*e->value<std::string_view>());
  }
  return out;
}

std::string LocatedTable::string(const std::string& key, const std::string& fallback) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  if (!n->is_string()) fail(key, "must be a string, not " + typeName(*n));
  return std::string(*n->value<std::string_view>());
}

std::vector<double> LocatedTable::numbers(const std::string& key,
                                          std::initializer_list<std::size_t> sizes,
                                          std::vector<double> fallback,
                                          const NumberRange& range) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of numbers, not " + typeName(*n));
  bool size_ok = sizes.size() == 0;
  for (auto s : sizes) size_ok = size_ok || a->size() == s;
  if (!size_ok) {
    const std::string expected =
        base::joined(sizes, " or ", [](std::size_t s) { return std::to_string(s); });
    fail(key, "must have " + expected + " entries (got " + std::to_string(a->size()) + ")");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string path = indexed(qualified(key), i);
    const double x = asNumber(*a->get(i), path);
    if (!range.contains(x))
      fail(a->get(i)->source(), path, "must be in " + range.text() + " (got " + exactText(x) + ")");
    out.push_back(x);
  }
  return out;
}

std::vector<std::vector<double>> LocatedTable::numberRows(
    const std::string& key, std::initializer_list<NumberRange> columns) const {
  const toml::node* n = t_.get(key);
  if (!n) return {};
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of rows of " + std::to_string(columns.size()) + " numbers");
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string path = indexed(qualified(key), i);
    const toml::array* row = a->get(i)->as_array();
    if (!row || row->size() != columns.size())
      fail(a->get(i)->source(), path,
           "must be a row of " + std::to_string(columns.size()) + " numbers");
    std::vector<double> values;
    for (const NumberRange& range : columns) {
      const std::size_t c = values.size();
      const double x = asNumber(*row->get(c), indexed(path, c));
      if (!range.contains(x))
        fail(row->get(c)->source(), indexed(path, c),
             "must be in " + range.text() + " (got " + exactText(x) + ")");
      values.push_back(x);
    }
    out.push_back(std::move(values));
  }
  return out;
}

Eigen::Vector3d LocatedTable::vec3(const std::string& key, const Eigen::Vector3d& fallback,
                                   const NumberRange& range) const {
  const auto v = numbers(key, {3}, {fallback.x(), fallback.y(), fallback.z()}, range);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::optional<LocatedTable> LocatedTable::table(const std::string& key) const {
  const toml::node* n = t_.get(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "must be a table, not " + typeName(*n));
  return LocatedTable(*n->as_table(), qualified(key), file_);
}

std::vector<LocatedTable> LocatedTable::tables(const std::string& key) const {
  std::vector<LocatedTable> out;
  const toml::node* n = t_.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of tables, not " + typeName(*n));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node* e = a->get(i);
    const std::string path = indexed(qualified(key), i);
    if (!e->is_table()) fail(e->source(), path, "must be a table, not " + typeName(*e));
    out.emplace_back(*e->as_table(), path, file_);
  }
  return out;
}

double LocatedTable::asNumber(const toml::node& n, const std::string& path) const {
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

}  // namespace spacearm::scenario
