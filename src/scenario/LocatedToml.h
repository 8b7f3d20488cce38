// Values read from a TOML table, each checked, with mistakes located as file:line:column: key.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "scenario/ScenarioError.h"

namespace spacearm::scenario {

using Location = toml::source_region;

// The allowed values of a number: [lo, hi], either end open; the message names it with its unit.
struct NumberRange {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  const char* unit = "";

  constexpr bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const;
};

constexpr NumberRange closed(double lo, double hi, const char* unit = "") {
  return {lo, hi, false, false, unit};
}
constexpr NumberRange positiveUpTo(double hi, const char* unit = "") {
  return {0, hi, true, false, unit};
}

// A number in a message, as short as it reads.
std::string shortText(double x);

// A table being read, with its dotted path for messages. Every reader throws ScenarioError.
class LocatedTable {
 public:
  LocatedTable(const toml::table& t, std::string path, const std::string& file)
      : t_(t), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const Location& where, const std::string& key,
                         const std::string& what) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string qualified(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  // Every key must be one of `known`; the first that is not is an error at its own position.
  void allowOnly(std::initializer_list<std::string_view> known) const;

  bool has(const std::string& key) const { return t_.contains(key); }
  bool isArray(const std::string& key) const {
    const toml::node* n = t_.get(key);
    return n && n->is_array();
  }

  // A number in `range` (the message says which range, and what was given).
  double number(const std::string& key, double fallback, const NumberRange& range) const;
  // A whole number in `range`.
  long integer(const std::string& key, long fallback, const NumberRange& range) const;
  bool boolean(const std::string& key, bool fallback) const;
  // `size` entries (0: any number of them).
  std::vector<std::string> strings(const std::string& key, std::size_t size,
                                   std::vector<std::string> fallback) const;
  const toml::node* node(const std::string& key) const { return t_.get(key); }
  std::string string(const std::string& key, const std::string& fallback) const;
  // A list of numbers of one of the allowed lengths.
  std::vector<double> numbers(const std::string& key, std::initializer_list<std::size_t> sizes,
                              std::vector<double> fallback, const NumberRange& range) const;
  // An array of rows, each of one number per column in that column's range (none: no rows).
  std::vector<std::vector<double>> numberRows(const std::string& key,
                                              std::initializer_list<NumberRange> columns) const;
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback,
                       const NumberRange& range) const;
  std::optional<LocatedTable> table(const std::string& key) const;
  // An array of tables ([[key]] or key = [{...}, ...]).
  std::vector<LocatedTable> tables(const std::string& key) const;
  const Location& where() const { return t_.source(); }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

 private:
  double asNumber(const toml::node& n, const std::string& path) const;

  const toml::table& t_;
  std::string path_;
  const std::string& file_;
};

}  // namespace spacearm::scenario
