// Rendering the pages: the context checked against the contract, then base::PageTemplate.
#include "report/pages/Pages.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <utility>
#include <vector>

#include "base/PageTemplate.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The contracts of Pages.h, in a small schema language: a string names a kind (text, value,
// bool, link, verdict, fig), an object lists keys (a trailing '?' marks an optional one), an
// array of one element is a list of that element. "fig" and "table" name the schemas below.
const json& indexSchema() {
  static const json schema = json::parse(R"({
    "kicker": "text", "title": "text", "subtitle?": "text", "page_notes?": ["text"],
    "paper": "bool",
    "study_systems?": {"systems": [{"name": "text", "sources": ["text"], "tables": ["table"],
                                    "figures": ["fig"], "picture?": "fig", "view?": "script",
                                    "cases": [{"name": "text", "page": "link", "last": "bool"}],
                                    "notes?": ["text"]}]},
    "claims?": [{"claim": "text", "evidence": "text", "verdict": "text",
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
    "fuzzy?": {"figures": ["fig"], "notes?": ["text"]},
    "cases": [{"name": "text", "description": "text", "page": "link", "ok": "bool",
               "joints": ["text"], "worst_joint?": "bool", "verdict": "text",
               "verdict_class": "text",
               "runs": [{"controller": "text", "ok": "bool", "iae": ["value"],
                         "overshoot": ["value"], "sse": ["value"], "peak_torque": "value",
                         "verdict": "text", "verdict_class": "text"}]}],
    "comparison": {"headers": ["text"], "rows": [{"cells": ["value"]}], "figures": ["fig"],
                   "note?": "text"},
    "frames?": {"filmstrip": "fig"},
    "scripts?": {"three": "link", "replay": "link", "licence": "link"},
    "readings?": [{"where": "text", "reading": "text", "reason": "text"}],
    "provenance": {"version": "text", "commit": "text", "build": "text",
                   "dependencies": [{"name": "text", "version": "text", "licence?": "text",
                                     "licence_file?": "link"}],
                   "scenarios": [{"name": "text", "source": "text", "sha256": "text",
                                  "urdf?": {"source": "text", "sha256": "text"},
                                  "estimate_urdf?": {"source": "text", "sha256": "text"}}]}
  })");
  return schema;
}

const json& caseSchema() {
  static const json schema = json::parse(R"({
    "title": "text", "index_page": "link", "index_kicker": "text", "index_label": "text",
    "page_notes?": ["text"],
    "case": {"name": "text", "description": "text", "source": "text"},
    "scenario?": {"toml": "link", "summary": "text", "tables": ["table"]},
    "frames?": {"frame?": "fig", "filmstrip?": "fig", "animation?": "fig", "replay?": "script"},
    "scripts?": {"three": "link", "replay": "link", "plots": "link", "licence": "link"},
    "comparison_figures": ["fig"], "comparison_note?": "text",
    "runs": [{"controller": "text", "ok": "bool", "failure?": "text", "trace_csv": "link",
              "metrics_json": "link", "figures": ["fig"], "figure_notes?": ["text"],
              "metrics": {"joints": ["text"],
                          "per_joint": [{"name": "text", "definition": "text", "unit": "text",
                                         "abbreviation?": "text", "values": ["text"]}],
                          "per_run": [{"name": "text", "definition": "text", "unit": "text",
                                       "value": "text"}],
                          "rows_by_joint?": "bool",
                          "by_joint?": [{"joint": "text", "values": ["text"]}],
                          "rows_limits?": "bool",
                          "limits?": [{"name": "text", "definition": "text", "unit": "text",
                                       "abbreviation?": "text", "values": ["text"]}],
                          "limits_by_joint?": [{"joint": "text", "values": ["text"]}]},
              "metrics_note?": "text", "verdict": "text", "verdict_class": "text",
              "verdict_reasons?": {"reasons": ["text"]}, "gain_note?": "text",
              "plot_data?": "script"}]
  })");
  return schema;
}

const json& sweepSchema() {
  static const json schema = json::parse(R"({
    "title": "text", "summary": "text",
    "data_href": "link", "data_name": "text", "data_is_database": "bool",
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
    if (kind == "script") {
      // Put in a <script> element unescaped: it must not end it (nor open a comment).
      if (!value.is_string() || value.get_ref<const std::string&>().find('<') != std::string::npos)
        throw ContextError{path, "must be a string without '<' (a script element's data)"};
      return value;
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

}  // namespace

PageError::PageError(const std::string& template_name, const std::string& message)
    : std::runtime_error(template_name + ": " + message), template_name_(template_name) {}

std::string formatNumber(const json& number) {
  return base::pageNumber(number);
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

std::string scriptText(const json& data) {
  const std::string text = data.dump(-1, ' ', false, json::error_handler_t::strict);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

Pages::Pages() = default;

Pages::Pages(fs::path templates_dir, fs::path assets_dir)
    : sources_(std::move(templates_dir), std::move(assets_dir)) {}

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
  try {
    const base::PageTemplate page(name, sources_);
    json conformed;
    try {
      if (!context.is_object())
        throw ContextError{"", "must be an object, not " + describe(context)};
      conformed = conform(schema, context, "");
      conformed.erase("style");
    } catch (const ContextError& e) {
      throw PageError(
          name, "context" + (e.path.empty() ? std::string() : ": " + e.path) + ": " + e.message);
    }
    return page.render(std::move(conformed));
  } catch (const base::PageTemplateError& e) {
    throw PageError(e.templateName(), e.message());
  }
}

}  // namespace spacearm::report
