// The tolerance table and the tolerance file.
#include "compare/Tolerances.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

#include "base/InputFile.h"
#include "base/JoinedText.h"
#include "compare/CompareError.h"
#include "sim/MetricCatalog.h"

namespace spacearm::compare {

namespace {

std::string leafOf(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// "tau2" -> "tau"; a name without joint digits is its own stem.
std::string stemOf(const std::string& column) {
  std::size_t end = column.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(column[end - 1]))) --end;
  return end == 0 ? column : column.substr(0, end);
}

bool contains(const std::vector<std::string>& names, const std::string& s) {
  return std::find(names.begin(), names.end(), s) != names.end();
}

class FileReader {
 public:
  explicit FileReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::source_region& at, const std::string& key,
                         const std::string& what) const {
    throw CompareError(file_ + ":" + std::to_string(at.begin.line) + ":" +
                       std::to_string(at.begin.column) + ": " + key + ": " + what);
  }

  double nonNegative(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) fail(n.source(), key, "must be a number");
    const double x = n.value<double>().value_or(-1);
    if (!std::isfinite(x) || x < 0) fail(n.source(), key, "must be a finite number >= 0");
    return x;
  }

  // NAME = { rtol = R, atol = A }: the keys given replace those of `base`.
  Tolerance tolerance(const toml::node& n, const std::string& key, Tolerance base) const {
    const toml::table* t = n.as_table();
    if (!t) fail(n.source(), key, "must be a table { rtol = R, atol = A }");
    for (const auto& [k, v] : *t) {
      const std::string name(k.str());
      if (name == "rtol")
        base.rtol = nonNegative(v, key + ".rtol");
      else if (name == "atol")
        base.atol = nonNegative(v, key + ".atol");
      else
        fail(k.source(), key + "." + name, "unknown key (rtol, atol)");
    }
    return base;
  }

  void read(const toml::table& root, ToleranceSettings& s) const {
    for (const auto& [k, v] : root) {
      const std::string section(k.str());
      const toml::table* t = v.as_table();
      if (section != "metrics" && section != "trace" && section != "images")
        fail(k.source(), section, "unknown table (metrics, trace, images)");
      if (!t) fail(v.source(), section, "must be a table");
      for (const auto& [ek, ev] : *t) {
        const std::string name(ek.str());
        const std::string key = section + "." + name;
        if (section == "metrics") {
          if (!contains(metricNames(), leafOf(name)))
            fail(ek.source(), key,
                 "not a metric of metrics.json (" + base::joined(metricNames(), ", ") + ")");
          s.metrics[name] = tolerance(ev, key, s.numbers);
        } else if (section == "trace") {
          if (!contains(traceColumnStems(), stemOf(name)))
            fail(ek.source(), key,
                 "not a trace column (" + base::joined(traceColumnStems(), ", ") + ")");
          s.trace[name] = tolerance(ev, key, s.numbers);
        } else if (name == "max_channel") {
          const double x = nonNegative(ev, key);
          if (x > 255 || x != std::floor(x)) fail(ev.source(), key, "must be an integer 0 to 255");
          s.images.max_channel = static_cast<int>(x);
        } else if (name == "share") {
          const double x = nonNegative(ev, key);
          if (x > 1) fail(ev.source(), key, "must be in [0, 1]");
          s.images.share = x;
        } else {
          fail(ek.source(), key, "unknown key (max_channel, share)");
        }
      }
    }
  }

 private:
  std::string file_;
};

}  // namespace

bool Tolerance::admits(double baseline, double changed) const {
  if (std::isnan(baseline) || std::isnan(changed))
    return std::isnan(baseline) && std::isnan(changed);
  if (baseline == changed) return true;  // also equal infinities
  if (std::isinf(baseline) || std::isinf(changed)) return false;
  return std::fabs(changed - baseline) <= atol + rtol * std::fabs(baseline);
}

const std::vector<std::string>& metricNames() {
  // The catalogue's keys, in its order (every metric metrics.json holds).
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& e : sim::metricCatalog()) out.push_back(e.key);
    return out;
  }();
  return names;
}

const std::vector<MetricToleranceEntry>& metricToleranceTable() {
  static const std::vector<MetricToleranceEntry> table = {
      {"chattering",
       {1e-3, 1e-9},
       "a sum over control samples: a sign change that moves by one sample moves it"},
      {"time_outside_boundary_s",
       {1e-3, 1e-9},
       "a time found between the integrator's steps: it moves with where they fall"},
      {"dV_rising_share", {0, 1e-3}, "a share of such times: it moves with where the steps fall"},
      {"dVM_rising_share", {0, 1e-3}, "as dV_rising_share, for dV_M/dt"}};
  return table;
}

const std::vector<std::string>& traceColumnStems() {
  static const std::vector<std::string> stems = {
      "t",       "q",    "dq",   "tau",  "base_yaw", "base_qw", "base_qx", "base_qy",
      "base_qz", "ee_x", "ee_y", "ee_z", "com_x",    "com_y",   "com_z",   "L_x",
      "L_y",     "L_z",  "ke",   "qd",   "e",        "de",      "S",       "V",
      "dV",      "VM",   "dVM",  "Kp",   "Kd",       "Ki",      "u",       "dist"};
  return stems;
}

Tolerance ToleranceSettings::forMetric(const std::string& path) const {
  const std::string leaf = leafOf(path);
  if (auto it = metrics.find(path); it != metrics.end()) return it->second;
  if (auto it = metrics.find(leaf); it != metrics.end()) return it->second;
  for (const auto& e : metricToleranceTable())
    if (e.metric == leaf)
      return {std::max(e.at_least.rtol, numbers.rtol), std::max(e.at_least.atol, numbers.atol)};
  return numbers;
}

Tolerance ToleranceSettings::forColumn(const std::string& column) const {
  if (auto it = trace.find(column); it != trace.end()) return it->second;
  if (auto it = trace.find(stemOf(column)); it != trace.end()) return it->second;
  return numbers;
}

namespace {

std::string shownNumber(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void checkNonNegative(double x, const std::string& name) {
  if (!std::isfinite(x) || x < 0)
    throw CompareError(name + ": must be a finite number >= 0, not " + shownNumber(x));
}

void checkImages(const ImageTolerance& t, const std::string& channel, const std::string& share) {
  if (t.max_channel < 0 || t.max_channel > 255)
    throw CompareError(channel + ": must be an integer 0 to 255, not " +
                       std::to_string(t.max_channel));
  if (!std::isfinite(t.share) || t.share < 0 || t.share > 1)
    throw CompareError(share + ": must be a number in [0, 1], not " + shownNumber(t.share));
}

}  // namespace

ToleranceSettings commandLineTolerances(double rtol, double atol, int image_tolerance,
                                        double image_share) {
  checkNonNegative(rtol, "--rtol");
  checkNonNegative(atol, "--atol");
  ToleranceSettings s;
  s.numbers = {rtol, atol};
  s.images = {image_tolerance, image_share};
  checkImages(s.images, "--image-tolerance", "--image-share");
  return s;
}

void checkTolerances(const ToleranceSettings& s) {
  checkNonNegative(s.numbers.rtol, "numbers.rtol");
  checkNonNegative(s.numbers.atol, "numbers.atol");
  for (const auto& [table, entries] : {std::pair{"metrics.", &s.metrics}, {"trace.", &s.trace}})
    for (const auto& [name, t] : *entries) {
      checkNonNegative(t.rtol, table + name + ".rtol");
      checkNonNegative(t.atol, table + name + ".atol");
    }
  checkImages(s.images, "images.max_channel", "images.share");
}

void readToleranceFile(const std::filesystem::path& file, ToleranceSettings& settings) {
  const std::string name = file.string();
  std::string text;
  try {
    text = base::readInputFile(file, kMaxToleranceFileBytes);
  } catch (const base::InputFileError& e) {
    throw CompareError(e.what());
  }
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw CompareError(name + ":" + std::to_string(e.source().begin.line) + ":" +
                       std::to_string(e.source().begin.column) + ": " +
                       std::string(e.description()));
  }
  FileReader(name).read(root, settings);
}

}  // namespace spacearm::compare
