// The order of a comparison: sides, cases and runs, metrics and traces, claims, images.
#include "compare/CompareReports.h"

#include <set>

#include "compare/CompareError.h"
#include "compare/ImageDifference.h"
#include "compare/ReportSide.h"
#include "compare/TraceDifference.h"
#include "compare/ValueDifference.h"

namespace spacearm::compare {

namespace fs = std::filesystem;

namespace {

// readReportSide has checked it once; it is read again (it may have changed since).
nlohmann::json readMetrics(const fs::path& file) {
  nlohmann::json j = parseJson(readText(file, kMaxMetricsBytes), file.string());
  checkMetrics(j, file.string());
  return j;
}

std::string caseOf(const std::string& run) {
  const auto slash = run.find('/');
  return slash == std::string::npos ? run : run.substr(0, slash);
}

void compareRuns(const ReportSide& a, const ReportSide& b, Comparison& out) {
  // Cases first (a report's runs are CASE/CONTROLLER): a missing case is one entry, not one a run.
  std::set<std::string> cases_a, cases_b;
  if (a.report) {
    for (const auto& [run, files] : a.runs) cases_a.insert(caseOf(run));
    for (const auto& [run, files] : b.runs) cases_b.insert(caseOf(run));
    for (const auto& c : cases_a)
      if (!cases_b.count(c)) out.one_sided.push_back({"case", c, true});
    for (const auto& c : cases_b)
      if (!cases_a.count(c)) out.one_sided.push_back({"case", c, false});
  }
  auto missingCase = [&](const std::string& run, const std::set<std::string>& other) {
    return a.report && !other.count(caseOf(run));
  };
  for (const auto& [run, fa] : a.runs) {
    const auto it = b.runs.find(run);
    if (it == b.runs.end()) {
      if (!missingCase(run, cases_b)) out.one_sided.push_back({"run", run, true});
      continue;
    }
    const RunFiles& fb = it->second;
    ++out.runs_compared;
    auto oneFile = [&](const fs::path& pa, const fs::path& pb, const char* name) {
      if (pa.empty() != pb.empty())
        out.one_sided.push_back({"file", run + "/" + name, !pa.empty()});
      return !pa.empty() && !pb.empty();
    };
    if (oneFile(fa.metrics_json, fb.metrics_json, "metrics.json"))
      out.metrics_compared += compareMetrics(run, readMetrics(fa.metrics_json),
                                             readMetrics(fb.metrics_json), out.tolerances, out);
    if (oneFile(fa.trace_csv, fb.trace_csv, "trace.csv"))
      out.columns_compared += compareTraces(
          run, parseTrace(readText(fa.trace_csv, kMaxTraceBytes), fa.trace_csv.string()),
          parseTrace(readText(fb.trace_csv, kMaxTraceBytes), fb.trace_csv.string()), out.tolerances,
          out);
  }
  for (const auto& [run, fb] : b.runs)
    if (!a.runs.count(run) && !missingCase(run, cases_a))
      out.one_sided.push_back({"run", run, false});
}

void compareImages(const ReportSide& a, const ReportSide& b, Comparison& out) {
  const std::set<std::string> in_a(a.images.begin(), a.images.end()),
      in_b(b.images.begin(), b.images.end());
  for (const std::string& path : a.images) {
    if (!in_b.count(path)) {
      out.one_sided.push_back({"image", path, true});
      continue;
    }
    ++out.images_compared;
    const std::string pa = readText(a.root / path, kMaxPngBytes),
                      pb = readText(b.root / path, kMaxPngBytes);
    if (pa == pb) continue;
    const graphics::raster::Image ia = decodeComparedPng(pa, (a.root / path).string());
    const graphics::raster::Image ib = decodeComparedPng(pb, (b.root / path).string());
    ImageChange c = imageDifference(path, ia, ib, out.tolerances.images);
    if (!imageMoved(c, out.tolerances.images)) continue;
    c.baseline_png = pa;
    c.changed_png = pb;
    out.images.push_back(std::move(c));
  }
  for (const std::string& path : b.images)
    if (!in_a.count(path)) out.one_sided.push_back({"image", path, false});
}

}  // namespace

Comparison compareReports(const fs::path& baseline, const fs::path& changed,
                          const ToleranceSettings& tolerances) {
  checkTolerances(tolerances);
  const ReportSide a = readReportSide(baseline), b = readReportSide(changed);
  if (a.report != b.report)
    throw CompareError((a.report ? changed : baseline).string() +
                       ": the output of spacearm run, compared with a report (" +
                       (a.report ? baseline : changed).string() + "): compare like with like");
  Comparison out;
  out.baseline = baseline.string();
  out.changed = changed.string();
  out.kind = a.report ? "report" : "run output";
  out.tolerances = tolerances;
  compareRuns(a, b, out);
  if (a.report) out.claims_compared = compareClaims(a.summary, b.summary, out);
  compareImages(a, b, out);
  return out;
}

}  // namespace spacearm::compare
