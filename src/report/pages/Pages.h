// The report's HTML pages (docs/command-line.md): index.html and one page per case,
// rendered from the mustache templates of <templates>/ with the style sheet <assets>/style.css
// inlined.
//
// A page is self-contained: the style is inlined in a <style> element, there is no script, no
// remote font, style or image; figures and data files are referenced by relative path. Every
// string of the context is HTML-escaped by the templates ({{ }}); only the style sheet is
// inserted unescaped ({{{style}}}).
//
// ---- The context contract -------------------------------------------------------------------
// The caller (the report command) passes one JSON object a page. Pages checks it against the
// contract below before rendering and throws PageError naming the template and the offending
// path ("index.html.mustache: context: claims[2].verdict_class: ...") when a required key is
// missing or has the wrong kind. Keys beyond the contract are allowed (and ignored by the
// templates). Kinds:
//   text    a string or a number (numbers are formatted: integers as integers, other doubles
//           with up to 6 significant digits, "NaN", "inf", "-inf"); pass a preformatted string
//           to choose the digits or to add a unit.
//   value   text or null; null (a metric that does not apply) renders as an empty cell, which
//           the style sheet shows as an en dash.
//   bool    true / false (shown as an "ok" / "failed" badge).
//   link    a relative file path, as a path, not a URL ("step/fig08-gains.png", "../index.html");
//           Pages percent-encodes it (spaces, '#', '?', '%', non-ASCII ...) so that the browser
//           opens exactly that file. Absolute paths, "//host" and "scheme:" are rejected.
//   fig     {"src": link, "alt": text, "caption"?: text, "width"?, "height"?: text (the image's
//           CSS size in px: the page shows it at that size, at most the column's width),
//           "density"?: text (image pixels per CSS px), "svg"?, "pdf"?: link (the same figure as
//           SVG and PDF)}; the image links to itself (a click opens it at full size), and the
//           SVG and PDF are linked under it (FigureContext.h fills these from the files)
//   table   {"title": text, "headers": [text], "rows": [{"cells": [value]}]} (the partial
//           "table": a titled table that scrolls sideways inside itself when wider than the page)
//   ?       marks an optional key (missing or null: the part is left out).
//
// index (renderIndex):
//   {"kicker": text ("Reproduction report", "Study report"), "title": text, "subtitle"?: text,
//    "style": filled by Pages (a caller's value is replaced),
//    "page_notes"?: [text],  (what the report was written without, atop the page)
//    "paper": bool,  (the paper's sections: claims, model or model_note, readings)
//    "study_systems"?: {"systems": [{"name": text, "sources": [text], "tables": [table],
//                                    "figures": [fig], "cases": as beyond's,
//                                    "notes"?: [text]}]}
//               (a study's systems, atop the page: where each was read from, its tables, its
//                checks),
//    "claims"?: [{"claim": text, "evidence": text, "verdict": text,
//                "verdict_class": "holds" | "caveat" | "fails"}],
//    "model"?: {"table4": [{"link", "L", "R", "m", "I": text}],
//              "table5": [{"link", "W", "lc", "m", "I", "W_printed", "lc_printed", "m_printed",
//                          "I_printed": value}],
//              "figures": [fig], "notes": [text]},
//    "model_note"?: text,  (shown in the model section, e.g. when there is no "model")
//    "beyond"?: {"systems": [{"name": text, "tables": [table], "figures": [fig],
//                             "cases": [{"name": text, "page": link, "last": bool}],
//                             "notes"?: [text]}]}
//               (the systems other than the paper's, with their checks and their cases),
//    "fuzzy"?: {"figures": [fig], "notes"?: [text]},
//    "cases": [{"name": text, "description": text, "page": link, "ok": bool,
//               "joints": [text] (the active joints' numbers, "2" first),
//               "runs": [{"controller": text, "ok": bool, "iae", "overshoot", "sse": [value]
//                         (one per joint, in the order of joints), "peak_torque": value}]}],
//    "comparison": {"headers": [text], "rows": [{"cells": [value]}], "figures": [fig],
//                   "note"?: text},
//    "frames"?: {"filmstrip": fig},
//    "readings"?: [{"where": text, "reading": text, "reason": text}],
//    "provenance": {"version": text, "commit": text, "build": text,
//                   "dependencies": [{"name": text, "version": text, "licence"?: text,
//                                     "licence_file"?: link}],
//                   "scenarios": [{"name": text, "source": text, "sha256": text,
//                                  "urdf"?, "estimate_urdf"?: {"source": text,
//                                                              "sha256": text}}]}}
//                  (the files the case's arm and the controller's model were read from)
//   Units in the cases table: IAE in rad s, overshoot in %, steady-state error in rad, peak
//   torque in N m (docs/metrics.md).
//
// case (renderCase):
//   {"title": text, "style": filled by Pages, "index_page": link (e.g. "index.html"),
//    "index_kicker": text, "index_label": text,  (the index's name: "Reproduction report",
//                                                  "reproduction report", or a study's)
//    "page_notes"?: [text],  (as the index's)
//    "case": {"name": text, "description": text, "source": text},
//    "scenario"?: {"toml": link, "summary": text, "tables": [table]},  (what was simulated)
//    "frames"?: {"frame"?: fig, "filmstrip"?: fig, "animation"?: fig},
//    "comparison_figures": [fig],
//    "comparison_note"?: text,  (given: the comparison section is replaced by this sentence)
//    "runs": [{"controller": text, "ok": bool, "failure"?: text, "trace_csv": link,
//              "metrics_json": link, "figures": [fig], "figure_notes"?: [text],
//              "metrics": {"joints": ["joint 2", ...],
//                          "per_joint": [{"name": text, "definition": text, "unit": text,
//                                         "values": [text]}],
//                          "per_run": [{"name": text, "definition": text, "unit": text,
//                                       "value": text}]},  (sim/MetricCatalog.h's entries)
//              "metrics_note"?: text}]}  (given: shown instead of the metrics table)
// sweep (renderSweep):
//   {"title": text, "summary": text,
//    "data_href": link, "data_name": text, "data_is_database": bool,  (the runs' file: the
//                                              sweep's sweep.sqlite, or a report's runs.csv)
//    "metrics": [{"name": text, "how": text, "plot"?: fig, "note"?: text}],
//    "controllers": [{"name": text, "ok_runs": text, "failed_runs": text,
//                     "worst": [{"run": text, "iae", "overshoot", "peak_torque": value,
//                                "command": text}]}],
//    "any_failed": bool,
//    "failed": [{"controller": text, "run": text, "reason": text, "command": text}],
//    "meta": [{"key": text, "value": text}]}
// All links are relative to the page's own folder.
// ----------------------------------------------------------------------------------------------
//
// Templates: <templates>/index.html.mustache, <templates>/case.html.mustache, and partials
// <templates>/partials/<name>.mustache (used as {{> name}}; a context key of the same name is a
// context error, so that no user string can ever be taken for a template).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "base/PageTemplate.h"

namespace spacearm::report {

// A template that cannot be read or parsed, or a context that breaks the contract. what() starts
// with the template's file name ("case.html.mustache: ...").
class PageError : public std::runtime_error {
 public:
  PageError(const std::string& template_name, const std::string& message);
  const std::string& templateName() const { return template_name_; }

 private:
  std::string template_name_;
};

// How a JSON number appears in a page ("3", "0.333333", "1.5e-07", "NaN", "inf").
std::string formatNumber(const nlohmann::json& number);

// Percent-encodes a relative path for an href/src attribute: every byte outside
// A-Z a-z 0-9 - . _ ~ / is written %XX. Throws std::invalid_argument for an empty or absolute
// path, a leading "//" or a "scheme:" prefix.
std::string relativeUrl(const std::string& path);

// JSON data as the text of a <script type="application/json"> element: compact, every '<'
// written \u003c (inside a string, the only place JSON has one), so that nothing in it can end
// the element. NaN and infinities are written null (JSON has no such numbers).
std::string scriptText(const nlohmann::json& data);

class Pages {
 public:
  // The templates and style sheet embedded in the program.
  Pages();
  // Those of a folder of templates (and its partials/) and a folder holding style.css, read at
  // each render (so that a missing case template does not stop the index): for working on
  // templates without a rebuild, and for tests.
  Pages(std::filesystem::path templates_dir, std::filesystem::path assets_dir);

  std::string renderIndex(const nlohmann::json& context) const;
  std::string renderCase(const nlohmann::json& context) const;
  std::string renderSweep(const nlohmann::json& context) const;

 private:
  std::string render(const std::string& template_name, const nlohmann::json& schema,
                     const nlohmann::json& context) const;

  base::PageSources sources_;  // embedded, or the folders
};

}  // namespace spacearm::report
