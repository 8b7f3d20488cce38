// Each section view's context for the templates (and summary.json's claims and scenarios).
#include "report/pages/SectionViews.h"

namespace spacearm::report {

namespace {

using nlohmann::json;

json toJson(const SourceFileView& v) {
  return {{"source", v.source}, {"sha256", v.sha256}};
}

json toJson(const DependencyView& v) {
  json j = {{"name", v.name}, {"version", v.version}};
  if (v.licence) j["licence"] = *v.licence;
  if (v.licence_file) j["licence_file"] = *v.licence_file;
  return j;
}

template <class View>
json array(const std::vector<View>& views) {
  json a = json::array();
  for (const View& v : views) a.push_back(toJson(v));
  return a;
}

}  // namespace

ProvenanceView provenanceView(const json& program) {
  ProvenanceView v;
  v.version = program.at("version").get<std::string>();
  v.commit = program.at("commit").get<std::string>();
  v.build = program.at("build").get<std::string>();
  for (const json& d : program.at("dependencies")) {
    DependencyView dep{d.at("name").get<std::string>(), d.at("version").get<std::string>(), {}, {}};
    if (d.contains("licence")) dep.licence = d.at("licence").get<std::string>();
    if (d.contains("licence_file")) dep.licence_file = d.at("licence_file").get<std::string>();
    v.dependencies.push_back(std::move(dep));
  }
  return v;
}

json toJson(const TableView& v) {
  json rows = json::array();
  for (const TableRowView& r : v.rows) {
    json row = {{"cells", r.cells}};
    if (r.row_class) row["class"] = *r.row_class;
    rows.push_back(std::move(row));
  }
  return {{"title", v.title}, {"headers", v.headers}, {"rows", std::move(rows)}};
}

json toJson(const ClaimRowView& v) {
  return {{"claim", v.claim},
          {"evidence", v.evidence},
          {"verdict", v.verdict},
          {"verdict_class", v.verdict_class}};
}

json toJson(const std::vector<ClaimRowView>& v) {
  return array(v);
}

json toJson(const ModelSectionView& v) {
  json t4 = json::array(), t5 = json::array();
  for (const Table4RowView& r : v.table4)
    t4.push_back({{"link", r.link}, {"L", r.L}, {"R", r.R}, {"m", r.m}, {"I", r.I}});
  for (const Table5RowView& r : v.table5)
    t5.push_back({{"link", r.link},
                  {"W", r.W},
                  {"lc", r.lc},
                  {"m", r.m},
                  {"I", r.I},
                  {"W_printed", r.W_printed},
                  {"lc_printed", r.lc_printed},
                  {"m_printed", r.m_printed},
                  {"I_printed", r.I_printed}});
  return {{"table4", t4}, {"table5", t5}, {"figures", toJson(v.figures)}, {"notes", v.notes}};
}

json toJson(const SystemSectionView& v) {
  json cases = json::array();
  for (const SystemCaseView& c : v.cases)
    cases.push_back({{"name", c.name}, {"page", c.page}, {"last", c.last}});
  json j = {{"name", v.name},
            {"cases", cases},
            {"tables", array(v.tables)},
            {"figures", toJson(v.figures)}};
  if (!v.notes.empty()) j["notes"] = v.notes;
  if (!v.sources.empty()) j["sources"] = v.sources;
  if (v.picture) j["picture"] = toJson(*v.picture);
  if (v.view) j["view"] = *v.view;
  return j;
}

json toJson(const FuzzySectionView& v) {
  json j = {{"figures", toJson(v.figures)}};
  if (!v.notes.empty()) j["notes"] = v.notes;
  return j;
}

json toJson(const RobustnessSectionView& v) {
  json tunings = json::array();
  for (const TunedFileView& t : v.tunings)
    tunings.push_back({{"case", t.case_name}, {"file", t.file}, {"command", t.command}});
  json j = {{"sweep_summary", v.sweep_summary},          {"sweep_command", v.sweep_command},
            {"sweep_table", toJson(v.sweep_table)},      {"runs_csv", v.runs_csv},
            {"has_tunings", !v.tunings.empty()},         {"tunings", tunings},
            {"comparison_summary", v.comparison_summary}};
  if (v.tuning_note) {
    j["tuning_note"] = *v.tuning_note;
  } else {
    j["tuning_table"] = toJson(v.tuning_table);
    j["comparison_table"] = toJson(v.comparison_table);
  }
  if (v.sweep_page) j["sweep_page"] = *v.sweep_page;
  if (v.figures) j["figures"] = toJson(*v.figures);
  if (v.figures_note) j["figures_note"] = *v.figures_note;
  return j;
}

json toJson(const ReadingView& v) {
  return {{"where", v.where}, {"reading", v.reading}, {"reason", v.reason}};
}

json toJson(const ScenarioSourceView& v) {
  json j = {{"name", v.name}, {"source", v.source}, {"sha256", v.sha256}};
  if (v.urdf) j["urdf"] = toJson(*v.urdf);
  if (v.estimate_urdf) j["estimate_urdf"] = toJson(*v.estimate_urdf);
  return j;
}

json toJson(const ProvenanceView& v) {
  return {{"version", v.version},
          {"commit", v.commit},
          {"build", v.build},
          {"dependencies", array(v.dependencies)},
          {"scenarios", array(v.scenarios)}};
}

json toJson(const ScenarioSectionView& v) {
  return {{"toml", v.toml}, {"summary", v.summary}, {"tables", array(v.tables)}};
}

json toJson(const FramesSectionView& v) {
  json j = json::object();
  if (v.frame) j["frame"] = toJson(*v.frame);
  if (v.filmstrip) j["filmstrip"] = toJson(*v.filmstrip);
  if (v.animation) j["animation"] = toJson(*v.animation);
  if (v.replay) j["replay"] = *v.replay;
  return j;
}

}  // namespace spacearm::report
