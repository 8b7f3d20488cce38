// The report pages: self-contained (every relative reference exists, nothing remote, the style
// inlined), escaped, and clear about template and context errors.
#include "TempDir.h"
#include "base/EmbeddedResources.h"
#include "report/pages/Pages.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A valid 1x1 RGB PNG.
const unsigned char kTinyPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
    0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
    0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
    0x9c, 0x63, 0x90, 0xf7, 0xef, 0x07, 0x00, 0x01, 0x8e, 0x00, 0xfe, 0x5f, 0xe3, 0xfa,
    0x3a, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

const std::string kEvil = "<script>alert(\"x\")</script> & \"q\"";
const std::string kEvilEscaped =
    "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &quot;q&quot;";

using test_support::TempDir;

void writeFile(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  ASSERT_TRUE(out.good()) << path;
}

void writePng(const fs::path& path) {
  writeFile(path, std::string(reinterpret_cast<const char*>(kTinyPng), sizeof kTinyPng));
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A run's metrics tables with one per-joint metric of value iae and one per-run metric.
json metrics(const std::string& iae) {
  return {{"joints", {"joint 2"}},
          {"per_joint",
           {{{"name", "integral of absolute error"},
             {"definition", "int |e_j| dt"},
             {"unit", "rad s"},
             {"values", {iae}}}}},
          {"per_run",
           {{{"name", "chattering"}, {"definition", ""}, {"unit", "N m"}, {"value", "0.5"}}}}};
}

json fig(const std::string& src, const std::string& alt, const std::string& caption) {
  return {{"src", src}, {"alt", alt}, {"caption", caption}};
}

// The figures the fixture references, relative to the output folder (index.html's folder).
const std::vector<std::string> kIndexImages = {"model/dem-equivalence.png", "model/momentum.png",
                                               "fuzzy/surface kp#1.png", "comparison/bars.png",
                                               "step/filmstrip.png"};
const std::vector<std::string> kCaseImages = {  // relative to cases/
    "step/fig08-gains.png", "step/fig09-trajectory.png", "step/frame.png", "step/anim.webp",
    "step/filmstrip.png"};

json indexContext(const std::string& case_name) {
  return {
      {"kicker", "Reproduction report"},
      {"paper", true},
      {"title", "Fuzzy sliding-mode-PID control of a free-floating space manipulator"},
      {"subtitle", "Kharabian (2014), reproduced"},
      {"claims",
       {{{"claim", "The FSMPID tracks the pulse"},
         {"evidence", "IAE 0.012 rad s"},
         {"verdict", "holds"},
         {"verdict_class", "holds"}},
        {{"claim", "dV/dt < 0"},
         {"evidence", "positive 3 % of the time"},
         {"verdict", "holds with caveat"},
         {"verdict_class", "caveat"}}}},
      {"model",
       {{"table4", {{{"link", 1}, {"L", 0.5}, {"R", 0.5}, {"m", 4}, {"I", 0.4}}}},
        {"table5",
         {{{"link", 1},
           {"W", 0.123456789},
           {"lc", "0.25"},
           {"m", 4},
           {"I", 0.4},
           {"W_printed", 0.12},
           {"lc_printed", nullptr},
           {"m_printed", 4},
           {"I_printed", 0.4}}}},
        {"figures",
         {fig("model/dem-equivalence.png", "DEM", "DEM equivalence"),
          fig("model/momentum.png", "Momentum", "Momentum conservation")}},
        {"notes", {"Table 5 is printed with two digits."}}}},
      {"fuzzy", {{"figures", {fig("fuzzy/surface kp#1.png", "K'p surface", "K'p over (e, de)")}}}},
      {"cases",
       {{{"name", case_name},
         {"description", "A step of 0.5 rad"},
         {"page", "cases/step.html"},
         {"ok", true},
         {"joints", {"2", "3"}},
         {"verdict", "settled"},
         {"verdict_class", "run-settled"},
         {"runs",
          {{{"controller", "fsmpid"},
            {"ok", true},
            {"iae", {0.0123, 0.02}},
            {"overshoot", {1.5, nullptr}},
            {"sse", {nullptr, 1e-7}},
            {"peak_torque", 12},
            {"verdict", "settled at 4.2 s"},
            {"verdict_class", "run-settled"}}}}}}},
      {"comparison",
       {{"headers", {"case", "controller", "IAE"}},
        {"rows", {{{"cells", {"step", "fsmpid", 0.0123}}}}},
        {"figures", {fig("comparison/bars.png", "Bars", "IAE by controller")}}}},
      {"frames", {{"filmstrip", fig("step/filmstrip.png", "Filmstrip", "Six poses")}}},
      {"readings",
       {{{"where", "Eq. (44)"}, {"reading", "V = 1/2 S^T S"}, {"reason", "as printed"}}}},
      {"provenance",
       {{"version", "0.1.0"},
        {"commit", "abc1234"},
        {"build", "Release, GCC 12"},
        {"dependencies", {{{"name", "Simbody"}, {"version", "3.7"}}}},
        {"scenarios", {{{"name", "step"}, {"source", "step.toml"}, {"sha256", "00ff"}}}}}}};
}

json caseContext(const std::string& case_name) {
  return {{"title", "Case " + case_name},
          {"index_page", "../index.html"},
          {"index_kicker", "Reproduction report"},
          {"index_label", "reproduction report"},
          {"case", {{"name", case_name}, {"description", "A step"}, {"source", "step.toml"}}},
          {"frames",
           {{"frame", fig("step/frame.png", "Frame", "t = 0 s")},
            {"filmstrip", fig("step/filmstrip.png", "Filmstrip", "Six poses")},
            {"animation", fig("step/anim.webp", "Animation", "The run")}}},
          {"comparison_figures", json::array()},
          {"runs",
           {{{"controller", "fsmpid"},
             {"ok", true},
             {"trace_csv", "step/fsmpid/trace.csv"},
             {"metrics_json", "step/fsmpid/metrics.json"},
             {"figures",
              {fig("step/fig08-gains.png", "Gains", "Fig. 8"),
               fig("step/fig09-trajectory.png", "Trajectory", "Fig. 9")}},
             {"metrics", metrics("0.0123")},
             {"verdict", "settled at 4.2 s"},
             {"verdict_class", "run-settled"}},
            {{"controller", "pid"},
             {"ok", false},
             {"failure", "integration failed at t = 3 s"},
             {"trace_csv", "step/pid/trace.csv"},
             {"metrics_json", "step/pid/metrics.json"},
             {"figures", json::array()},
             {"metrics", metrics("—")},
             {"verdict", "failed"},
             {"verdict_class", "run-failed"}}}}};
}

// Writes the fixture's files and both pages under `out`.
void writeFixture(const fs::path& out, const std::string& case_name) {
  for (const auto& f : kIndexImages) writePng(out / f);
  for (const auto& f : kCaseImages) writePng(out / "cases" / f);
  for (const auto* c : {"fsmpid", "pid"}) {
    writeFile(out / "cases/step" / c / "trace.csv", "t,q2\n0,0\n");
    writeFile(out / "cases/step" / c / "metrics.json", "{}\n");
  }
  const Pages pages;
  writeFile(out / "index.html", pages.renderIndex(indexContext(case_name)));
  writeFile(out / "cases/step.html", pages.renderCase(caseContext(case_name)));
}

std::string htmlUnescape(std::string s) {
  const std::vector<std::pair<std::string, std::string>> entities = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&#39;", "'"}};
  for (const auto& [from, to] : entities)
    for (std::size_t p; (p = s.find(from)) != std::string::npos;) s.replace(p, from.size(), to);
  for (std::size_t p; (p = s.find("&amp;")) != std::string::npos;) s.replace(p, 5, "&");
  return s;
}

std::string percentDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() + 0 &&
        std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Every src= and href= value of a page (quoted or not), HTML entities decoded.
std::vector<std::string> references(const std::string& html) {
  static const std::regex attr(R"re(\b(?:src|href)\s*=\s*("([^"]*)"|'([^']*)'|([^\s>]+)))re",
                               std::regex::icase);
  std::vector<std::string> refs;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator();
       ++it) {
    const auto& m = *it;
    refs.push_back(htmlUnescape(m[2].matched   ? m[2].str()
                                : m[3].matched ? m[3].str()
                                               : m[4].str()));
  }
  return refs;
}

bool isRemote(const std::string& ref) {
  static const std::regex scheme("^\\s*[A-Za-z][A-Za-z0-9+.-]*:");
  return ref.rfind("//", 0) == 0 || std::regex_search(ref, scheme);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Checks every reference of `page` and returns the files it references (paths relative to the
// output folder `out`).
std::set<std::string> checkReferences(const fs::path& out, const fs::path& page) {
  const std::string html = readFile(page);
  std::set<std::string> files;
  const auto all = references(html);
  for (const auto& ref : std::set<std::string>(all.begin(), all.end())) {  // each once
    EXPECT_FALSE(isRemote(ref)) << page << ": remote reference " << ref;
    EXPECT_FALSE(!ref.empty() && ref.front() == '/') << page << ": absolute reference " << ref;
    if (ref.empty()) {
      ADD_FAILURE() << page << ": empty reference";
      continue;
    }
    if (ref.front() == '#') {  // a fragment of this page: the id must exist
      EXPECT_NE(html.find("id=\"" + ref.substr(1) + "\""), std::string::npos)
          << page << ": no element with id " << ref;
      continue;
    }
    const std::string file = percentDecode(ref.substr(0, ref.find_first_of("#?")));
    const fs::path target = (page.parent_path() / file).lexically_normal();
    EXPECT_TRUE(fs::is_regular_file(target))
        << page << ": " << ref << " -> " << target << " does not exist";
    files.insert(target.lexically_relative(out).generic_string());
  }
  return files;
}

TEST(Pages, EveryRelativeReferenceExists) {
  TempDir dir("spacearm-pages");
  writeFixture(dir.path(), "step");
  const auto from_index = checkReferences(dir.path(), dir.path() / "index.html");
  const auto from_case = checkReferences(dir.path(), dir.path() / "cases/step.html");

  // The check saw the fixture's references (it does not pass by finding none).
  for (const auto& f : kIndexImages) EXPECT_TRUE(from_index.count(f)) << f;
  EXPECT_TRUE(from_index.count("cases/step.html"));
  for (const auto& f : kCaseImages) EXPECT_TRUE(from_case.count("cases/" + f)) << f;
  EXPECT_TRUE(from_case.count("index.html"));
  EXPECT_TRUE(from_case.count("cases/step/pid/trace.csv"));
  EXPECT_TRUE(from_case.count("cases/step/fsmpid/metrics.json"));

  // And the check does fail on a reference to a file that is not there.
  fs::remove(dir.path() / "model/momentum.png");
  EXPECT_NONFATAL_FAILURE(checkReferences(dir.path(), dir.path() / "index.html"),
                          "model/momentum.png");
}

TEST(Pages, PathsArePercentEncoded) {
  const std::string html = Pages().renderIndex(indexContext("step"));
  EXPECT_NE(html.find("src=\"fuzzy/surface%20kp%231.png\""), std::string::npos);
  EXPECT_EQ(relativeUrl("a b/c#d?e%f.png"), "a%20b/c%23d%3Fe%25f.png");
  EXPECT_EQ(relativeUrl("../index.html"), "../index.html");
  EXPECT_EQ(relativeUrl("\xc3\xa9.png"), "%C3%A9.png");
}

TEST(Pages, NothingRemote) {
  const Pages pages;
  for (const std::string& html :
       {pages.renderIndex(indexContext("step")), pages.renderCase(caseContext("step"))}) {
    const std::string l = lower(html);
    EXPECT_EQ(l.find("http://"), std::string::npos);
    EXPECT_EQ(l.find("https://"), std::string::npos);
    EXPECT_EQ(l.find("@import"), std::string::npos);
    EXPECT_EQ(l.find("@font-face"), std::string::npos);
    EXPECT_EQ(l.find("<script"), std::string::npos);
    EXPECT_EQ(l.find("<link"), std::string::npos);
    EXPECT_EQ(l.find("<iframe"), std::string::npos);
    static const std::regex remote_url(R"(url\(\s*['"]?\s*([a-z][a-z0-9+.-]*:|//))");
    EXPECT_FALSE(std::regex_search(l, remote_url));
    for (const auto& ref : references(html)) EXPECT_FALSE(isRemote(ref)) << ref;
  }
}

TEST(Pages, RemoteOrAbsoluteLinksAreRejected) {
  const Pages pages;
  for (const std::string bad :
       {"https://example.org/x.png", "http://x/y.png", "//cdn.example.org/x.png", "/etc/x.png",
        "javascript:alert(1)", "data:image/png;base64,AAAA", "C:/x.png", ""}) {
    json ctx = indexContext("step");
    ctx["fuzzy"]["figures"][0]["src"] = bad;
    try {
      pages.renderIndex(ctx);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const PageError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("index.html.mustache"), std::string::npos) << what;
      EXPECT_NE(what.find("fuzzy.figures[0].src"), std::string::npos) << what;
    }
  }
  json ctx = caseContext("step");
  ctx["index_page"] = "https://example.org/";
  EXPECT_THROW(pages.renderCase(ctx), PageError);
}

TEST(Pages, UserStringsAreEscaped) {
  const Pages pages;
  json index = indexContext(kEvil);
  index["title"] = kEvil;
  index["claims"][0]["evidence"] = kEvil;
  index["readings"][0]["reason"] = kEvil;
  json case_ctx = caseContext(kEvil);
  case_ctx["runs"][1]["failure"] = kEvil;
  case_ctx["runs"][0]["figures"][0]["alt"] = kEvil;
  case_ctx["runs"][0]["figures"][0]["caption"] = kEvil;
  for (const std::string& html : {pages.renderIndex(index), pages.renderCase(case_ctx)}) {
    EXPECT_EQ(lower(html).find("<script"), std::string::npos);
    EXPECT_EQ(html.find("alert(\"x\")"), std::string::npos);
    EXPECT_EQ(html.find("& \"q\""), std::string::npos);
    EXPECT_NE(html.find(kEvilEscaped), std::string::npos);
    // Every occurrence of the name is the escaped one.
    std::size_t count = 0;
    for (std::size_t p = html.find("alert("); p != std::string::npos;
         p = html.find("alert(", p + 1)) {
      ++count;
      EXPECT_EQ(html.compare(p, 12, "alert(&quot;"), 0);
    }
    EXPECT_GE(count, 3u);
  }
  // Mustache tags in a user string are text, not template.
  json braces = indexContext("{{{style}}}{{#cases}}x{{/cases}}");
  const std::string html = pages.renderIndex(braces);
  EXPECT_NE(html.find("{{{style}}}{{#cases}}x{{/cases}}"), std::string::npos);
}

TEST(Pages, StyleIsInlined) {
  const std::string css = readFile((fs::path(SPACEARM_SOURCE_DIR) / "assets") / "style.css");
  ASSERT_GT(css.size(), 500u);
  const Pages pages;
  for (const std::string& html :
       {pages.renderIndex(indexContext("step")), pages.renderCase(caseContext("step"))}) {
    const auto open = html.find("<style>");
    const auto close = html.find("</style>");
    ASSERT_NE(open, std::string::npos);
    ASSERT_NE(close, std::string::npos);
    EXPECT_NE(html.substr(open, close - open).find(css), std::string::npos);
    EXPECT_EQ(html.find("<style>", open + 1), std::string::npos);  // once
  }

  // The style comes from the assets folder given, and a caller's "style" is replaced.
  TempDir dir("spacearm-pages");
  writeFile(dir.path() / "style.css", "body { color: #123456; }\n");
  json ctx = indexContext("step");
  ctx["style"] = "</style><script>bad()</script>";
  const std::string html =
      Pages((fs::path(SPACEARM_SOURCE_DIR) / "templates"), dir.path()).renderIndex(ctx);
  EXPECT_NE(html.find("<style>\nbody { color: #123456; }\n"), std::string::npos);
  EXPECT_EQ(html.find("bad()"), std::string::npos);

  // A style sheet that would close the element is refused.
  writeFile(dir.path() / "style.css", "b{}</STYLE><script>x()</script>");
  EXPECT_THROW(Pages((fs::path(SPACEARM_SOURCE_DIR) / "templates"), dir.path())
                   .renderIndex(indexContext("step")),
               PageError);
}

TEST(Pages, MissingTemplateIsAClearError) {
  TempDir dir("spacearm-pages");
  const Pages pages(dir.path() / "no-such-dir", fs::path(SPACEARM_SOURCE_DIR) / "assets");
  try {
    pages.renderIndex(indexContext("step"));
    FAIL() << "no error";
  } catch (const PageError& e) {
    EXPECT_EQ(e.templateName(), "index.html.mustache");
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("index.html.mustache: ", 0), 0u) << what;
    EXPECT_NE(what.find((dir.path() / "no-such-dir" / "index.html.mustache").string()),
              std::string::npos)
        << what;
  }
  try {
    pages.renderCase(caseContext("step"));
    FAIL() << "no error";
  } catch (const PageError& e) {
    EXPECT_EQ(e.templateName(), "case.html.mustache");
  }
}

TEST(Pages, BrokenTemplateOrPartialIsAClearError) {
  TempDir dir("spacearm-pages");
  writeFile(dir.path() / "index.html.mustache", "<p>{{#claims}}{{claim}}</p>\n");
  try {
    Pages(dir.path(), fs::path(SPACEARM_SOURCE_DIR) / "assets").renderIndex(indexContext("step"));
    FAIL() << "no error";
  } catch (const PageError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("index.html.mustache: ", 0), 0u) << what;
    EXPECT_NE(what.find("claims"), std::string::npos) << what;  // kainjow names the section
  }
  writeFile(dir.path() / "case.html.mustache", "{{> nowhere}}\n");
  try {
    Pages(dir.path(), fs::path(SPACEARM_SOURCE_DIR) / "assets").renderCase(caseContext("step"));
    FAIL() << "no error";
  } catch (const PageError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("case.html.mustache: ", 0), 0u) << what;
    EXPECT_NE(what.find("nowhere"), std::string::npos) << what;
  }
  // A broken partial names the partial.
  writeFile(dir.path() / "case.html.mustache", "{{> bad}}\n");
  writeFile(dir.path() / "partials/bad.mustache", "{{#runs}}oops\n");
  try {
    Pages(dir.path(), fs::path(SPACEARM_SOURCE_DIR) / "assets").renderCase(caseContext("step"));
    FAIL() << "no error";
  } catch (const PageError& e) {
    EXPECT_NE(std::string(e.what()).find("runs"), std::string::npos) << e.what();
  }
}

TEST(Pages, ContextErrorsNameTheTemplateAndThePath) {
  const Pages pages;
  auto expectError = [&](const json& ctx, bool index, const std::string& needle) {
    try {
      index ? pages.renderIndex(ctx) : pages.renderCase(ctx);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const PageError& e) {
      const std::string what = e.what();
      EXPECT_EQ(
          what.rfind(index ? "index.html.mustache: context" : "case.html.mustache: context", 0), 0u)
          << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  json ctx = indexContext("step");
  ctx.erase("kicker");
  expectError(ctx, true, "kicker: missing");
  ctx = indexContext("step");
  ctx["claims"][1]["verdict_class"] = "great";
  expectError(ctx, true, "claims[1].verdict_class");
  ctx = indexContext("step");
  ctx["cases"][0]["runs"][0]["ok"] = "yes";
  expectError(ctx, true, "cases[0].runs[0].ok: must be a boolean");
  ctx = indexContext("step");
  ctx["model"]["table4"] = json::object();
  expectError(ctx, true, "model.table4: must be an array");
  expectError(json::array(), true, "must be an object");
  json c = caseContext("step");
  c["runs"][0].erase("metrics_json");
  expectError(c, false, "runs[0].metrics_json: missing");
  c = caseContext("step");
  c["case"]["figure"] = "{{{style}}}";  // a key named like a partial
  expectError(c, false, "case.figure");
}

TEST(Pages, NumbersAndNulls) {
  EXPECT_EQ(formatNumber(json(3)), "3");
  EXPECT_EQ(formatNumber(json(-12)), "-12");
  EXPECT_EQ(formatNumber(json(18446744073709551615ull)), "18446744073709551615");
  EXPECT_EQ(formatNumber(json(2.0)), "2");
  EXPECT_EQ(formatNumber(json(1.0 / 3.0)), "0.333333");
  EXPECT_EQ(formatNumber(json(0.123456789)), "0.123457");
  EXPECT_EQ(formatNumber(json(1.5e-7)), "1.5e-07");
  EXPECT_EQ(formatNumber(json(-0.0)), "0");
  EXPECT_EQ(formatNumber(json(std::nan(""))), "NaN");
  EXPECT_EQ(formatNumber(json(-std::numeric_limits<double>::infinity())), "-inf");
  EXPECT_THROW(formatNumber(json("1")), std::invalid_argument);

  const std::string html = Pages().renderIndex(indexContext("step"));
  EXPECT_NE(html.find("<span class=\"computed\">0.123457</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"computed\">0.25</span>"), std::string::npos);  // string kept
  EXPECT_NE(html.find("<span class=\"printed\"></span>"), std::string::npos);       // null
  EXPECT_NE(html.find("<td>1e-07</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>12</td>"), std::string::npos);
  EXPECT_NE(html.find("<td></td>"), std::string::npos);  // sse of joint 2: null, an empty cell
}

TEST(Pages, OptionalPartsAndVerdicts) {
  const Pages pages;
  json ctx = indexContext("step");
  std::string html = pages.renderIndex(ctx);
  EXPECT_NE(html.find("<span class=\"badge holds\">holds</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"badge caveat\">holds with caveat</span>"), std::string::npos);
  EXPECT_NE(html.find("id=\"frames\""), std::string::npos);
  EXPECT_NE(html.find("<a href=\"cases/step.html\">step</a>"), std::string::npos);
  ctx.erase("frames");
  ctx.erase("subtitle");
  html = pages.renderIndex(ctx);
  EXPECT_EQ(html.find("id=\"frames\""), std::string::npos);
  EXPECT_EQ(html.find("href=\"#frames\""), std::string::npos);
  EXPECT_EQ(html.find("class=\"subtitle\""), std::string::npos);

  // A failed run shows its failure; a run without one shows none (no leak from another run).
  json c = caseContext("step");
  html = pages.renderCase(c);
  EXPECT_NE(html.find("integration failed at t = 3 s"), std::string::npos);
  std::size_t failures = 0;
  for (std::size_t p = html.find("class=\"failure\""); p != std::string::npos;
       p = html.find("class=\"failure\"", p + 1))
    ++failures;
  EXPECT_EQ(failures, 1u);
  // A figure without a caption has only its file links under it, even inside a captioned run.
  c["runs"][0]["figures"][0].erase("caption");
  c["runs"][0]["caption"] = "LEAKED";
  html = pages.renderCase(c);
  EXPECT_EQ(html.find("LEAKED"), std::string::npos);
  EXPECT_NE(html.find("alt=\"Gains\"></a><figcaption><span class=\"files\">"), std::string::npos);
}

}  // namespace
}  // namespace spacearm::report

namespace spacearm::report {
namespace {

// The program carries the templates, the style sheet, the fonts and the scripts: the same bytes
// as the source tree's, every one of them; and three.js and its licence, those of Debian's
// libjs-three it was built with.
TEST(EmbeddedResources, AreTheSourceTreesFiles) {
  const fs::path root = SPACEARM_SOURCE_DIR;
  std::vector<std::string> on_disk;
  for (const auto& e : fs::recursive_directory_iterator(root / "templates"))
    if (e.path().extension() == ".mustache") on_disk.push_back(fs::relative(e.path(), root));
  for (const auto& e : fs::directory_iterator(root / "assets" / "fonts"))
    if (e.path().extension() == ".ttf") on_disk.push_back(fs::relative(e.path(), root));
  for (const auto& e : fs::directory_iterator(root / "assets" / "js"))
    if (e.path().extension() == ".js") on_disk.push_back(fs::relative(e.path(), root));
  on_disk.push_back("assets/style.css");
  on_disk.push_back("vendor/three/copyright");
  on_disk.push_back("vendor/three/three.min.js");
  std::sort(on_disk.begin(), on_disk.end());
  std::vector<std::string> embedded;
  for (const auto& r : base::embeddedResources()) {
    embedded.emplace_back(r.path);
    const fs::path file = r.path == "vendor/three/three.min.js" ? fs::path(SPACEARM_THREE_JS)
                          : r.path == "vendor/three/copyright"  ? fs::path(SPACEARM_THREE_COPYRIGHT)
                                                                : root / std::string(r.path);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    EXPECT_TRUE(s.str() == r.bytes) << r.path;
  }
  EXPECT_EQ(embedded, on_disk);
  EXPECT_FALSE(base::embeddedResource("templates/nope.mustache"));
  // The pages made from them equal those made from the source tree's folders.
  EXPECT_EQ(Pages().renderIndex(indexContext("step")),
            Pages(root / "templates", root / "assets").renderIndex(indexContext("step")));
}

// A figure's size, density and files: the image at its CSS size, linked to itself, its SVG and
// PDF linked; without them, neither attributes nor links (and nothing taken from the run).
TEST(Pages, FigureSizeAndFileLinks) {
  json c = caseContext("step");
  json& f = c["runs"][0]["figures"][0];
  f["width"] = 440;
  f["height"] = 448;
  f["density"] = 2.0;
  f["svg"] = "step/fsmpid/fig 08.svg";
  f["pdf"] = "step/fsmpid/fig 08.pdf";
  c["runs"][0]["width"] = 7777;  // must not leak into the other figure
  const std::string html = Pages().renderCase(c);
  const std::string src = f["src"];
  EXPECT_NE(html.find("<a class=\"full-size\" href=\"" + relativeUrl(src) +
                      "\" title=\"Open at full size\"><img src=\"" + relativeUrl(src) +
                      "\" alt=\"Gains\" width=\"440\" height=\"448\" data-density=\"2\"></a>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<a href=\"step/fsmpid/fig%2008.svg\" type=\"image/svg+xml\">SVG</a>"),
            std::string::npos);
  EXPECT_NE(html.find("<a href=\"step/fsmpid/fig%2008.pdf\" type=\"application/pdf\">PDF</a>"),
            std::string::npos);
  EXPECT_EQ(html.find("7777"), std::string::npos);
  EXPECT_NE(html.find("alt=\"Trajectory\"></a>"), std::string::npos);  // no size given: none
  f["svg"] = "/abs.svg";
  EXPECT_THROW(Pages().renderCase(c), PageError);
}

}  // namespace
}  // namespace spacearm::report
