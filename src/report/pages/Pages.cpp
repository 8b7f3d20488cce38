// Rendering the pages: the context checked against the contract, converted to mustache data.
#include "report/pages/Pages.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <kainjow/mustache.hpp>

#include "base/EmbeddedResources.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
namespace mstch = kainjow::mustache;
using nlohmann::json;

// The contracts of Pages.h, in a small schema language: a string names a kind (text, value,
// bool, link, verdict, fig), an object lists keys (a trailing '?' marks an optional one), an
// array of one element is a list of that element. "fig" and "table" name the schemas below.
const json& indexSchema() {
  static const json schema = json::parse(R"({
    "title": "text", "subtitle?": "text", "page_notes?": ["text"],
    "claims": [{"claim": "text", "evidence": "text", "verdict": "text",
                "verdict_class": "verdict"}],
    "model?": {"table4": [{"link": "text", "L": "text", "R": "text", "m": "text", "I": "text"}],
              "table5": [{"link": "text", "W": "value", "lc": "value", "m": "value",
                          "I": "value", "W_printed": "value", "lc_printed": "value",
                          "m_printed": "value", "I_printed": "value"}],
              "figures": ["fig"], "notes": ["text"]},
    "model_note?": "text",
    "beyond?": {"systems": [{"name": "text", "tables": ["table"], "figures": ["fig"],
                             "cases": [{"name": "text", "page": "link", "last": "bool"}],
                             "notes?": ["text"]}]},
    "fuzzy": {"figures": ["fig"], "notes?": ["text"]},
    "cases": [{"name": "text", "description": "text", "page": "link", "ok": "bool",
               "joints": ["text"],
               "runs": [{"controller": "text", "ok": "bool", "iae": ["value"],
                         "overshoot": ["value"], "sse": ["value"], "peak_torque": "value"}]}],
    "comparison": {"headers": ["text"], "rows": [{"cells": ["value"]}], "figures": ["fig"],
                   "note?": "text"},
    "frames?": {"filmstrip": "fig"},
    "readings": [{"where": "text", "reading": "text", "reason": "text"}],
    "provenance": {"version": "text", "commit": "text", "build": "text",
                   "dependencies": [{"name": "text", "version": "text"}],
                   "scenarios": [{"name": "text", "source": "text", "sha256": "text",
                                  "urdf?": {"source": "text", "sha256": "text"},
                                  "estimate_urdf?": {"source": "text", "sha256": "text"}}]}
  })");
  return schema;
}

const json& caseSchema() {
  static const json schema = json::parse(R"({
    "title": "text", "index_page": "link", "page_notes?": ["text"],
    "case": {"name": "text", "description": "text", "source": "text"},
    "scenario?": {"toml": "link", "summary": "text", "tables": ["table"]},
    "frames?": {"frame?": "fig", "filmstrip?": "fig", "animation?": "fig"},
    "comparison_figures": ["fig"], "comparison_note?": "text",
    "runs": [{"controller": "text", "ok": "bool", "failure?": "text", "trace_csv": "link",
              "metrics_json": "link", "figures": ["fig"], "figure_notes?": ["text"],
              "metrics": {"joints": ["text"],
                          "per_joint": [{"name": "text", "definition": "text", "unit": "text",
                                         "values": ["text"]}],
                          "per_run": [{"name": "text", "definition": "text", "unit": "text",
                                       "value": "text"}]},
              "metrics_note?": "text"}]
  })");
  return schema;
}

const json& sweepSchema() {
  static const json schema = json::parse(R"({
    "title": "text", "summary": "text",
    "metrics": [{"name": "text", "how": "text", "plot?": "fig", "note?": "text"}],
    "controllers": [{"name": "text", "ok_runs": "text", "failed_runs": "text",
                     "worst": [{"run": "text", "iae": "value", "overshoot": "value",
                                "peak_torque": "value", "command": "text"}]}],
    "any_failed": "bool",
    "failed": [{"controller": "text", "run": "text", "reason": "text", "command": "text"}],
    "meta": [{"key": "text", "value": "text"}]
  })");
  return schema;
}

const json& figureSchema() {
  static const json schema = json::parse(R"({"src": "link", "alt": "text", "caption?": "text",
                                            "width?": "text", "height?": "text",
                                            "density?": "text", "svg?": "link", "pdf?": "link"})");
  return schema;
}

const json& tableSchema() {
  static const json schema =
      json::parse(R"({"title": "text", "headers": ["text"], "rows": [{"cells": ["value"]}]})");
  return schema;
}

struct ContextError {
  std::string path, message;
};

std::string describe(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "binary data";
}

// Checks `value` against `schema` and returns it with its links percent-encoded.
json conform(const json& schema, const json& value, const std::string& path) {
  if (schema.is_string()) {
    const auto& kind = schema.get_ref<const std::string&>();
    if (kind == "fig") return conform(figureSchema(), value, path);
    if (kind == "table") return conform(tableSchema(), value, path);
    const bool text = value.is_string() || value.is_number();
    if (kind == "text") {
      if (!text) throw ContextError{path, "must be a string or a number, not " + describe(value)};
      return value;
    }
    if (kind == "value") {
      if (!text && !value.is_null())
        throw ContextError{path, "must be a string, a number or null, not " + describe(value)};
      return value;
    }
    if (kind == "bool") {
      if (!value.is_boolean())
        throw ContextError{path, "must be a boolean, not " + describe(value)};
      return value;
    }
    if (kind == "link") {
      if (!value.is_string())
        throw ContextError{path, "must be a relative path (a string), not " + describe(value)};
      try {
        return relativeUrl(value.get<std::string>());
      } catch (const std::invalid_argument& e) {
        throw ContextError{path, e.what()};
      }
    }
    if (kind == "verdict") {
      static const std::vector<std::string> verdicts{"holds", "caveat", "fails"};
      if (!value.is_string() ||
          std::find(verdicts.begin(), verdicts.end(), value.get<std::string>()) == verdicts.end())
        throw ContextError{path, "must be one of \"holds\", \"caveat\", \"fails\", not " +
                                     (value.is_string() ? "\"" + value.get<std::string>() + "\""
                                                        : describe(value))};
      return value;
    }
    throw std::logic_error("Pages: unknown schema kind " + kind);
  }
  if (schema.is_array()) {
    if (!value.is_array()) throw ContextError{path, "must be an array, not " + describe(value)};
    json out = json::array();
    for (std::size_t i = 0; i < value.size(); ++i)
      out.push_back(conform(schema.front(), value[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  if (!value.is_object()) throw ContextError{path, "must be an object, not " + describe(value)};
  json out = value;  // keys beyond the contract pass through unchanged
  for (const auto& [raw_key, sub] : schema.items()) {
    const bool optional = !raw_key.empty() && raw_key.back() == '?';
    const std::string key = optional ? raw_key.substr(0, raw_key.size() - 1) : raw_key;
    const std::string sub_path = path.empty() ? key : path + "." + key;
    const auto it = value.find(key);
    const bool nullable = sub.is_string() && sub.get_ref<const std::string&>() == "value";
    if (it == value.end() || (it->is_null() && !nullable)) {
      if (!optional) throw ContextError{sub_path, it == value.end() ? "missing" : "is null"};
      // Kept as null (false to mustache): a missing key would otherwise be looked up in the
      // enclosing objects and show their value.
      out[key] = nullptr;
      continue;
    }
    out[key] = conform(sub, *it, sub_path);
  }
  return out;
}

// A key that names a partial would let a context string be rendered as a template.
void checkNoPartialKeys(const json& value, const std::map<std::string, std::string>& partials,
                        const std::string& path) {
  if (value.is_object()) {
    for (const auto& [key, sub] : value.items()) {
      const std::string sub_path = path.empty() ? key : path + "." + key;
      if (partials.count(key))
        throw ContextError{sub_path,
                           "the key \"" + key + "\" is the name of a partial template; rename it"};
      checkNoPartialKeys(sub, partials, sub_path);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      checkNoPartialKeys(value[i], partials, path + "[" + std::to_string(i) + "]");
  }
}

mstch::data toData(const json& v) {
  switch (v.type()) {
    case json::value_t::object: {
      mstch::data d{mstch::data::type::object};
      for (const auto& [key, sub] : v.items()) d.set(key, toData(sub));
      return d;
    }
    case json::value_t::array: {
      mstch::data d{mstch::data::type::list};
      for (const auto& sub : v) d.push_back(toData(sub));
      return d;
    }
    case json::value_t::string:
      return mstch::data{v.get<std::string>()};
    case json::value_t::boolean:
      return mstch::data{v.get<bool>()};
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return mstch::data{formatNumber(v)};
    case json::value_t::null:
      return mstch::data{false};
    default:
      throw ContextError{"", "binary data cannot be rendered"};
  }
}

std::string readFile(const fs::path& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  if (!ok) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  ok = !in.bad();
  return ss.str();
}

// The {{> name}} tags of a template.
std::vector<std::string> partialReferences(const std::string& text) {
  static const std::regex tag(R"(\{\{>\s*([^\s}]+)\s*\}\})");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator();
       ++it)
    names.push_back((*it)[1].str());
  return names;
}

bool containsStyleEnd(const std::string& css) {
  std::string lower(css.size(), '\0');
  std::transform(css.begin(), css.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("</style") != std::string::npos;
}

}  // namespace

PageError::PageError(const std::string& template_name, const std::string& message)
    : std::runtime_error(template_name + ": " + message), template_name_(template_name) {}

std::string formatNumber(const json& number) {
  if (number.is_number_unsigned()) return std::to_string(number.get<std::uint64_t>());
  if (number.is_number_integer()) return std::to_string(number.get<std::int64_t>());
  if (!number.is_number_float()) throw std::invalid_argument("formatNumber: not a number");
  const double x = number.get<double>();
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return "0";  // also -0
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 6);
  return std::string(buf, res.ptr);
}

std::string relativeUrl(const std::string& path) {
  if (path.empty()) throw std::invalid_argument("an empty path");
  if (path.front() == '/' || path.front() == '\\')
    throw std::invalid_argument("\"" + path + "\" is not a relative path");
  static const std::regex scheme("^[A-Za-z][A-Za-z0-9+.-]*:");
  if (std::regex_search(path, scheme))
    throw std::invalid_argument("\"" + path + "\" is a URL, not a relative path");
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

Pages::Pages() = default;

Pages::Pages(fs::path templates_dir, fs::path assets_dir)
    : templates_dir_(std::move(templates_dir)), assets_dir_(std::move(assets_dir)) {}

std::string Pages::where(const std::string& relative) const {
  if (!templates_dir_) return "embedded:" + relative;
  return relative.rfind("templates/", 0) == 0
             ? (*templates_dir_ / relative.substr(std::strlen("templates/"))).string()
             : (*assets_dir_ / relative.substr(std::strlen("assets/"))).string();
}

std::optional<std::string> Pages::source(const std::string& relative) const {
  if (!templates_dir_) {
    const auto bytes = base::embeddedResource(relative);
    return bytes ? std::optional<std::string>(std::string(*bytes)) : std::nullopt;
  }
  bool ok = false;
  std::string text = readFile(where(relative), ok);
  return ok ? std::optional<std::string>(std::move(text)) : std::nullopt;
}

std::map<std::string, std::string> Pages::partials(const std::string& template_name) const {
  std::map<std::string, std::string> out;  // by name, in name order
  const std::string suffix = ".mustache";
  auto take = [&](const std::string& file) {
    if (file.size() <= suffix.size() ||
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
      return;
    const std::string name = file.substr(0, file.size() - suffix.size());
    const auto text = source("templates/partials/" + file);
    if (!text)
      throw PageError(template_name,
                      "cannot read the partial " + where("templates/partials/" + file));
    out[name] = *text;
  };
  if (!templates_dir_) {
    const std::string prefix = "templates/partials/";
    for (const auto& r : base::embeddedResources())
      if (r.path.rfind(prefix, 0) == 0) take(std::string(r.path.substr(prefix.size())));
    return out;
  }
  std::error_code ec;
  const fs::path dir = *templates_dir_ / "partials";
  if (fs::is_directory(dir, ec))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) take(entry.path().filename().string());
  return out;
}

std::string Pages::renderIndex(const json& context) const {
  return render("index.html.mustache", indexSchema(), context);
}

std::string Pages::renderCase(const json& context) const {
  return render("case.html.mustache", caseSchema(), context);
}

std::string Pages::renderSweep(const json& context) const {
  return render("sweep.html.mustache", sweepSchema(), context);
}

std::string Pages::render(const std::string& name, const json& schema, const json& context) const {
  const auto found = source("templates/" + name);
  if (!found) throw PageError(name, "cannot read the template " + where("templates/" + name));
  const std::string& text = *found;

  // Partials: every templates/partials/<name>.mustache, in name order.
  const std::map<std::string, std::string> partials = this->partials(name);
  for (const auto& ref : partialReferences(text))
    if (!partials.count(ref))
      throw PageError(name, "the partial \"" + ref + "\" does not exist (" +
                                where("templates/partials/" + ref + ".mustache") + ")");
  for (const auto& [partial_name, partial_text] : partials)
    for (const auto& ref : partialReferences(partial_text))
      if (!partials.count(ref))
        throw PageError(partial_name + ".mustache",
                        "the partial \"" + ref + "\" does not exist (used by " + name + ")");

  const auto found_style = source("assets/style.css");
  if (!found_style)
    throw PageError(name, "cannot read the style sheet " + where("assets/style.css"));
  const std::string& style = *found_style;
  if (containsStyleEnd(style))
    throw PageError(name, "the style sheet " + where("assets/style.css") + " contains \"</style\"");

  mstch::mustache tmpl{text};
  if (!tmpl.is_valid()) throw PageError(name, tmpl.error_message());

  mstch::data data;
  try {
    if (!context.is_object()) throw ContextError{"", "must be an object, not " + describe(context)};
    json conformed = conform(schema, context, "");
    conformed.erase("style");
    checkNoPartialKeys(conformed, partials, "");
    conformed["style"] = style;
    data = toData(conformed);
  } catch (const ContextError& e) {
    throw PageError(
        name, "context" + (e.path.empty() ? std::string() : ": " + e.path) + ": " + e.message);
  }
  for (const auto& [partial_name, partial_text] : partials) {
    const std::string body = partial_text;
    data.set(partial_name, mstch::data{mstch::partial{[body] { return body; }}});
  }

  std::string html = tmpl.render(data);
  if (!tmpl.is_valid()) throw PageError(name, tmpl.error_message());
  return html;
}

}  // namespace spacearm::report
