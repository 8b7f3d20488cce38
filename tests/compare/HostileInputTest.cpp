// Files a hostile or broken report could hold: each refused by name, in bounded time and memory.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "TempDir.h"
#include "compare/CompareError.h"
#include "compare/CompareReports.h"
#include "compare/ImageDifference.h"
#include "compare/ReportSide.h"
#include "compare/Tolerances.h"
#include "compare/TraceDifference.h"
#include "compare/ValueDifference.h"

namespace spacearm::compare {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const CompareError& e) {
    return e.what();
  }
  return "no error";
}

// A run output with one metrics.json whose text is `metrics`.
fs::path runOutput(const fs::path& root, const std::string& metrics) {
  write(root / "pid" / "trace.csv", "t,q2\n0,1\n");
  write(root / "pid" / "metrics.json", metrics);
  return root;
}

// The first 24 bytes of a PNG: signature and IHDR of width x height (then nothing).
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
  std::string b = "\x89PNG\r\n\x1a\n";
  auto word = [&](std::uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) b += static_cast<char>((x >> s) & 0xff);
  };
  word(13);
  b += "IHDR";
  word(width);
  word(height);
  b += std::string("\x08\x06\x00\x00\x00", 5);
  word(0);  // CRC (not checked before the size)
  return b;
}

TEST(HostileInput, AMetricsJsonNestedTooDeepIsRefusedBeforeItIsParsed) {
  test_support::TempDir d("spacearm-hostile");
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const fs::path root = runOutput(d.path() / "a", deep);
  const fs::path file = root / "pid" / "metrics.json";
  EXPECT_EQ(errorOf([&] { readReportSide(root); }),
            file.string() +
                ": arrays and objects nested deeper than 64 levels (at byte 64); not "
                "a file spacearm wrote");
  // Brackets inside strings are not nesting; 64 levels are read.
  const std::string ok = "{\"format_version\": 2, \"s\": \"" + std::string(100, '[') +
                         "\", \"d\": " + std::string(63, '[') + std::string(63, ']') + "}";
  EXPECT_NO_THROW(parseJson(ok, "x.json"));
}

// Found by compare_json_fuzz: nlohmann reports a number beyond a double as out_of_range, not as
// a parse_error; it escaped as another exception, without the file's name.
TEST(HostileInput, ANumberBeyondADoubleIsNotJsonNamingTheFile) {
  EXPECT_EQ(
      errorOf([] { parseJson("{\"format_version\": 2, \"x\": 2.02e0828236476346956}", "m.json"); }),
      "m.json: not JSON: [json.exception.out_of_range.406] number overflow parsing "
      "'2.02e0828236476346956'");
}

TEST(HostileInput, FlatteningDeepMetricsDoesNotRecurse) {
  nlohmann::json j = 1.5;
  for (int i = 0; i < 100000; ++i) j = nlohmann::json::array({std::move(j)});
  nlohmann::json metrics = {{"format_version", 2}, {"deep", std::move(j)}};
  const auto flat = flattenMetrics(metrics);
  ASSERT_EQ(flat.size(), 1u);
  EXPECT_EQ(flat.begin()->first.substr(0, 8), "deep.0.0");
  EXPECT_EQ(flat.begin()->second, 1.5);
}

TEST(HostileInput, ANumericClaimIsATypeErrorAtItsJsonPath) {
  test_support::TempDir d("spacearm-hostile");
  write(d.path() / "B" / "summary.json",
        R"({"format_version": 2, "claims": [{"claim": "a", "verdict": "holds"},)"
        R"( {"claim": "b"}, {"claim": 3, "verdict": "holds"}]})");
  EXPECT_EQ(errorOf([&] { readReportSide(d.path() / "B"); }),
            (d.path() / "B" / "summary.json").string() +
                ": /claims/2/claim: expected a string, got a number");
  write(d.path() / "C" / "summary.json",
        R"({"format_version": 2, "claims": [{"claim": "a", "evidence": [1]}]})");
  EXPECT_EQ(errorOf([&] { readReportSide(d.path() / "C"); }),
            (d.path() / "C" / "summary.json").string() +
                ": /claims/0/evidence: expected a string, got an array");
  write(d.path() / "D" / "summary.json", R"({"format_version": 2, "claims": {"claim": "a"}})");
  EXPECT_EQ(
      errorOf([&] { readReportSide(d.path() / "D"); }),
      (d.path() / "D" / "summary.json").string() + ": /claims: expected an array, got an object");
  write(d.path() / "E" / "summary.json", R"({"format_version": "2", "claims": []})");
  EXPECT_EQ(errorOf([&] { readReportSide(d.path() / "E"); }),
            (d.path() / "E" / "summary.json").string() +
                ": /format_version: expected an integer, got a string");
}

TEST(HostileInput, APipeUnderAReadNameIsRefusedWithoutBlocking) {
  test_support::TempDir d("spacearm-hostile");
  const fs::path root = runOutput(d.path() / "a", R"({"format_version": 2})");
  fs::remove(root / "pid" / "trace.csv");
  ASSERT_EQ(::mkfifo((root / "pid" / "trace.csv").c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { readReportSide(root); }),
            (root / "pid" / "trace.csv").string() +
                ": is a pipe (FIFO), not a regular file; refusing to read it");
  fs::create_directories(d.path() / "b");
  ASSERT_EQ(::mkfifo((d.path() / "b" / "summary.json").c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { readReportSide(d.path() / "b"); }),
            (d.path() / "b" / "summary.json").string() +
                ": is a pipe (FIFO), not a regular file; refusing to read it");
  // A tolerance file too.
  ASSERT_EQ(::mkfifo((d.path() / "tol.toml").c_str(), 0600), 0);
  ToleranceSettings s;
  EXPECT_EQ(errorOf([&] { readToleranceFile(d.path() / "tol.toml", s); }),
            (d.path() / "tol.toml").string() +
                ": is a pipe (FIFO), not a regular file; refusing to read it");
}

TEST(HostileInput, FilesOverTheirBoundAreRefusedBySize) {
  test_support::TempDir d("spacearm-hostile");
  const fs::path root = runOutput(d.path() / "a", std::string(kMaxMetricsBytes + 1, ' '));
  EXPECT_EQ(errorOf([&] { readReportSide(root); }),
            (root / "pid" / "metrics.json").string() + ": is " +
                std::to_string(kMaxMetricsBytes + 1) +
                " bytes, over the limit of 8 MiB for this kind of file");
  write(d.path() / "tol.toml", std::string(kMaxToleranceFileBytes + 1, '#'));
  ToleranceSettings s;
  EXPECT_EQ(errorOf([&] { readToleranceFile(d.path() / "tol.toml", s); }),
            (d.path() / "tol.toml").string() + ": is " +
                std::to_string(kMaxToleranceFileBytes + 1) +
                " bytes, over the limit of 1 MiB for this kind of file");
}

TEST(HostileInput, AHugePngIsRefusedFromItsHeaderBeforeItIsDecoded) {
  EXPECT_EQ(errorOf([] { decodeComparedPng(pngHeader(20000, 20000), "a/fig.png"); }),
            "a/fig.png: a PNG of 20000 x 20000 pixels, over the 16384 pixels a side and 32 "
            "Mpixel in all that compare decodes; not a figure spacearm wrote");
  EXPECT_EQ(errorOf([] { checkedPngSize(pngHeader(8192, 8192), "b.png"); }),
            "b.png: a PNG of 8192 x 8192 pixels, over the 16384 pixels a side and 32 Mpixel in "
            "all that compare decodes; not a figure spacearm wrote");
  EXPECT_EQ(checkedPngSize(pngHeader(16384, 2048), "c.png").width, 16384u);
  EXPECT_EQ(errorOf([] { checkedPngSize(pngHeader(0, 5), "d.png"); }),
            "d.png: a PNG of 0 x 5 pixels (empty)");
  EXPECT_EQ(errorOf([] { checkedPngSize("GIF89a", "e.png"); }),
            "e.png: not a PNG (no PNG signature)");
  // Through a comparison: refused at once, nothing decoded.
  test_support::TempDir d("spacearm-hostile");
  const std::string metrics = R"({"format_version": 2})";
  runOutput(d.path() / "a", metrics);
  runOutput(d.path() / "b", metrics);
  write(d.path() / "a" / "pid" / "big.png", pngHeader(20000, 20000) + "a");
  write(d.path() / "b" / "pid" / "big.png", pngHeader(20000, 20000) + "b");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf([&] { compareReports(d.path() / "a", d.path() / "b", {}); }),
            (d.path() / "a" / "pid" / "big.png").string() +
                ": a PNG of 20000 x 20000 pixels, over the 16384 pixels a side and 32 Mpixel in "
                "all that compare decodes; not a figure spacearm wrote");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(HostileInput, ATraceOfMillionsOfColumnsOrANanTimeIsRefused) {
  EXPECT_EQ(errorOf([] { parseTrace(std::string(3000000, ',') + "\n", "w/trace.csv"); }),
            "w/trace.csv:1: 3000001 columns, over the 4096 a trace may have");
  EXPECT_EQ(errorOf([] { parseTrace("t,q2\n0,1\nnan,2\n", "w/trace.csv"); }),
            "w/trace.csv:3: t: 'nan' is not a finite time");
  EXPECT_EQ(errorOf([] { parseTrace("t,q2\n0,1\n1," + std::string(100000, ',') + "\n", "x"); }),
            "x:3: 100002 cells, the header has 2");
}

// Found by compare_trace_fuzz: with a column name twice, the second was compared with the first
// of the other side, and a trace moved against itself.
TEST(HostileInput, ATraceColumnNamedTwiceIsRefused) {
  EXPECT_EQ(errorOf([] { parseTrace("t,Ki3,Ki3\n0,1,2\n", "w/trace.csv"); }),
            "w/trace.csv:1: column 'Ki3' is there twice");
}

TEST(HostileInput, NanInfAndNegativeTolerancesAreRefusedByName) {
  EXPECT_EQ(errorOf([] { commandLineTolerances(NAN, 1e-9, 0, 0); }),
            "--rtol: must be a finite number >= 0, not nan");
  EXPECT_EQ(errorOf([] { commandLineTolerances(1e-6, INFINITY, 0, 0); }),
            "--atol: must be a finite number >= 0, not inf");
  EXPECT_EQ(errorOf([] { commandLineTolerances(-1, 1e-9, 0, 0); }),
            "--rtol: must be a finite number >= 0, not -1");
  EXPECT_EQ(errorOf([] { commandLineTolerances(1e-6, 1e-9, 0, NAN); }),
            "--image-share: must be a number in [0, 1], not nan");
  EXPECT_EQ(errorOf([] { commandLineTolerances(1e-6, 1e-9, 256, 0); }),
            "--image-tolerance: must be an integer 0 to 255, not 256");
  // Whatever the caller, compareReports refuses them before it reads a file.
  ToleranceSettings s;
  s.metrics["iae"] = {NAN, 0};
  EXPECT_EQ(errorOf([&] { compareReports("/nonexistent/a", "/nonexistent/b", s); }),
            "metrics.iae.rtol: must be a finite number >= 0, not nan");
  s = {};
  s.images.share = -0.5;
  EXPECT_EQ(errorOf([&] { compareReports("/nonexistent/a", "/nonexistent/b", s); }),
            "images.share: must be a number in [0, 1], not -0.5");
  // And a tolerance file's nan, inf and text.
  test_support::TempDir d("spacearm-hostile");
  const fs::path f = d.path() / "tol.toml";
  for (const auto& [text, what] : std::vector<std::pair<std::string, std::string>>{
           {"[metrics]\niae = { rtol = nan }\n",
            ":2:16: metrics.iae.rtol: must be a finite number >= 0"},
           {"[trace]\nq = { atol = -inf }\n", ":2:14: trace.q.atol: must be a finite number >= 0"},
           {"[images]\nshare = nan\n", ":2:9: images.share: must be a finite number >= 0"},
           {"[metrics]\niae = { rtol = \"0.1\" }\n",
            ":2:16: metrics.iae.rtol: must be a number"}}) {
    write(f, text);
    ToleranceSettings t;
    EXPECT_EQ(errorOf([&] { readToleranceFile(f, t); }), f.string() + what) << text;
  }
}

}  // namespace
}  // namespace spacearm::compare
