// `spacearm report` end to end on arms and cases beyond the paper's: a 3-link arm under pid and
// ctc, a 2-link arm with a tilted joint axis, an open-loop case, the 6-joint URDF arm; one
// report of the four.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;
using spacearm::testing::readFile;

const char* kCases[] = {"three-link-pid-ctc.toml", "tilted-axis.toml", "open-loop-push.toml",
                        "urdf-six-joint.toml"};

std::string scenarios() {
  std::string s;
  for (const char* c : kCases)
    s += " '" + std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/any-arm/" + c + "'";
  return s;
}

std::map<std::string, std::string> allFiles(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = readFile(e.path());
  return files;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The report of the four cases into a/, and again (one job) into b/: made by the ctest fixture
// report_any_arm_reports, or here when the test runs on its own.
class ReportAnyArm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = SPACEARM_ANY_ARM_DIR;
    ok_ = fs::exists(root_ / "a" / "index.html") && fs::exists(root_ / "b" / "index.html");
    if (ok_) return;
    fs::remove_all(root_);
    fs::create_directories(root_);
    const auto a = spacearm::testing::spacearm("report" + scenarios() + " --out '" +
                                               (root_ / "a").string() + "' --jobs 2");
    ok_ = a.status == 0;
    log_ = a.out;
    const auto b = spacearm::testing::spacearm("report" + scenarios() + " --out '" +
                                               (root_ / "b").string() + "' --jobs 1");
    ok_ = ok_ && b.status == 0;
    log_ += b.out;
  }
  void SetUp() override { ASSERT_TRUE(ok_) << log_; }
  static fs::path a() { return root_ / "a"; }
  static fs::path root_;
  static bool ok_;
  static std::string log_;
};
fs::path ReportAnyArm::root_;
bool ReportAnyArm::ok_ = false;
std::string ReportAnyArm::log_;

TEST_F(ReportAnyArm, EveryLinkedFileExists) {
  const std::regex attr(R"re((?:src|href)="([^"]*)")re");
  int refs = 0;
  for (const fs::path& page :
       {a() / "index.html", a() / "three-link" / "index.html", a() / "tilted-axis" / "index.html",
        a() / "open-loop-push" / "index.html", a() / "urdf-six-joint" / "index.html"}) {
    ASSERT_TRUE(fs::exists(page)) << page;
    const std::string html = readFile(page);
    for (std::sregex_iterator it(html.begin(), html.end(), attr), end; it != end; ++it) {
      std::string ref = (*it)[1];
      if (ref.empty() || ref[0] == '#') continue;
      EXPECT_TRUE(fs::exists(page.parent_path() / ref.substr(0, ref.find('#'))))
          << page << " -> " << ref;
      ++refs;
    }
  }
  EXPECT_GT(refs, 60);
}

TEST_F(ReportAnyArm, EveryJointIsInTheTables) {
  const std::string index = readFile(a() / "index.html");
  // The three-link case's row in the cases table has three IAE, overshoot and SSE columns.
  for (const char* h :
       {"IAE e<sub>2</sub>", "IAE e<sub>3</sub>", "IAE e<sub>4</sub>", "Overshoot 4", "SSE 4"})
    EXPECT_TRUE(contains(index, h)) << h;
  // The six-joint arm's case gives each run's worst joint, and so does the comparison, which
  // spans it: a column per joint up to three joints only (docs/metrics.md).
  EXPECT_TRUE(contains(index, "<th scope=\"col\">IAE, worst joint</th>"));
  EXPECT_TRUE(contains(index,
                       "<th scope=\"col\">IAE, worst joint</th><th scope=\"col\">"
                       "overshoot %, worst joint</th>"));
  EXPECT_FALSE(contains(index, "IAE\u2087"));
  // The bars: one figure per metric, a panel per case with its joints grouped.
  EXPECT_TRUE(fs::exists(a() / "comparison" / "bars-iae.png"));
  EXPECT_TRUE(fs::exists(a() / "comparison" / "bars-overshoot.png"));
  EXPECT_FALSE(fs::exists(a() / "comparison" / "bars-iae4.png"));
  const std::string page = readFile(a() / "three-link" / "index.html");
  // The run's metrics: a column per joint, a row per metric.
  for (const char* cell :
       {"<th scope=\"col\">joint 2</th><th scope=\"col\">joint 3</th><th "
        "scope=\"col\">joint 4</th><th scope=\"col\" class=\"unit\">Unit</th>",
        "<th scope=\"row\">integral of absolute error<span",
        "<th scope=\"row\">steady-state error<span class=\"definition\">max |e_j| "
        "over the last 10 % of the time since the last reference change</span></th>"})
    EXPECT_TRUE(contains(page, cell)) << cell;
  // Joint 4's IAE in the table is the one of metrics.json.
  const auto m = nlohmann::json::parse(readFile(a() / "three-link" / "ctc" / "metrics.json"));
  char iae4[32];
  std::snprintf(iae4, sizeof iae4, "%.4f", m["joints"]["4"]["iae"].get<double>());
  EXPECT_GT(m["joints"]["4"]["iae"].get<double>(), 0.01);  // the arm moved
  EXPECT_TRUE(contains(index, std::string("<td>") + iae4 + "</td>")) << iae4;
  // The six-joint arm's metrics: a row per joint, the metrics' short names the columns.
  const std::string six = readFile(a() / "urdf-six-joint" / "index.html");
  EXPECT_TRUE(contains(six, "<table class=\"numeric metrics by-joint\">"));
  EXPECT_TRUE(contains(six, "<th scope=\"col\" title=\"integral of absolute error\">IAE"));
}

TEST_F(ReportAnyArm, FiguresForEveryListedLawThatApply) {
  for (const char* law : {"pid", "ctc"}) {
    const fs::path d = a() / "three-link" / law;
    for (const char* fig : {"fig09-trajectory", "fig10-error", "fig11-torque", "base-attitude",
                            "end-effector-path", "phase-portrait"})
      EXPECT_TRUE(fs::exists(d / (std::string(fig) + ".png"))) << law << " " << fig;
    for (const char* fig :
         {"fig08-gains", "fig12-sliding-surface", "fig13-lyapunov", "fig14-lyapunov-rate"})
      EXPECT_FALSE(fs::exists(d / (std::string(fig) + ".png"))) << law << " " << fig;
  }
  const std::string page = readFile(a() / "three-link" / "index.html");
  EXPECT_TRUE(contains(page, "No Fig. 8 (gains) for ctc: ctc keeps its gains constant"));
  EXPECT_TRUE(contains(page, "No Fig. 12 (sliding surface), Fig. 13 (V and V_M) or Fig. 14"));
  // The sliding-mode law of the tilted arm gets them all.
  for (const char* fig : {"fig08-gains", "fig12-sliding-surface", "fig13-lyapunov"})
    EXPECT_TRUE(fs::exists(a() / "tilted-axis" / "fsmpid" / (std::string(fig) + ".png"))) << fig;
}

TEST_F(ReportAnyArm, OpenLoopRunIsOkEverywhereWithItsFigures) {
  const auto m =
      nlohmann::json::parse(readFile(a() / "open-loop-push" / "open-loop" / "metrics.json"));
  EXPECT_TRUE(m["ok"].get<bool>());
  EXPECT_TRUE(m["effort"].is_null());  // no tracking metric for prescribed torques
  const auto s = nlohmann::json::parse(readFile(a() / "summary.json"));
  int open_loop = 0;
  for (const auto& r : s["runs"])
    if (r["case"] == "open-loop-push") {
      ++open_loop;
      EXPECT_TRUE(r["ok"].get<bool>());
    }
  EXPECT_EQ(open_loop, 1);
  const std::string page = readFile(a() / "open-loop-push" / "index.html");
  // Judged as what it is: an open-loop run, nothing to settle.
  EXPECT_TRUE(contains(page, "<span class=\"badge run-open-loop\">open loop</span>"));
  EXPECT_FALSE(contains(page, "badge run-failed"));
  EXPECT_EQ(m["verdict"]["verdict"], "open-loop");
  EXPECT_FALSE(contains(page, "<h2>Comparison</h2>"));
  EXPECT_FALSE(contains(page, "desired pose"));  // no reference: no desired-pose ghost drawn
  EXPECT_TRUE(
      contains(readFile(a() / "tilted-axis" / "index.html"), "the desired pose as a faint ghost"));
  EXPECT_FALSE(contains(page, "<th scope=\"row\">iae"));
  const fs::path d = a() / "open-loop-push" / "open-loop";
  for (const char* fig :
       {"q", "dq", "momentum", "ke", "fig11-torque", "base-attitude", "end-effector-path"})
    EXPECT_TRUE(fs::exists(d / (std::string(fig) + ".png"))) << fig;
  EXPECT_FALSE(fs::exists(d / "fig10-error.png"));
  const std::string index = readFile(a() / "index.html");
  EXPECT_FALSE(contains(index, "badge run-failed"));
}

// A report of files is a study: its systems atop the page (the paper's system, which the
// open-loop case simulates, in the paper's own sections).
TEST_F(ReportAnyArm, TheStudyShowsEachOtherSystem) {
  const std::string index = readFile(a() / "index.html");
  ASSERT_TRUE(contains(index, "<section id=\"systems\">"));
  EXPECT_FALSE(contains(index, "<section id=\"beyond\">"));
  EXPECT_TRUE(contains(index, "The system of three-link (3 active joints)"));
  EXPECT_TRUE(contains(index, "The system of tilted-axis (2 active joints)"));
  // A URDF's system by its robot's name, and the file it was read from.
  EXPECT_TRUE(contains(index, "servicing-arm (6 active joints)"));
  EXPECT_TRUE(contains(index, "Read from the URDF robot servicing-arm, "));
  EXPECT_TRUE(contains(index, "<a href=\"urdf-six-joint/index.html\">urdf-six-joint</a>"));
  // The open-loop case simulates the paper's system: Table 4, not a table of its own.
  EXPECT_FALSE(contains(index, "The system of open-loop-push"));
  EXPECT_TRUE(contains(index, "<td>(0, 0.6, 0.8)</td>"));  // the tilted axis
  // The DEM by Eq. (11) of the 3-link arm (masses 4, 1, 0.8, 0.5 kg; M = 6.3 kg), its table the
  // first after "The system of three-link": W_1 = R_1 m_1 / M, l_c2 = L_2 m_1 / M,
  // W_2 = L_2 m_1 / M + R_2 (m_1 + m_2) / M.
  const std::string three = index.substr(index.find("The system of three-link"));
  const std::smatch row1 = [&] {
    std::smatch m;
    std::regex_search(three, m, std::regex("<td>1′</td><td>\\(([^,]+), 0, 0\\)</td>"));
    return m;
  }();
  ASSERT_EQ(row1.size(), 2u);
  // Ten significant digits on the page (scenario.toml keeps every digit).
  EXPECT_NEAR(std::stod(row1[1]), 0.4 * 4 / 6.3, 1e-10);
  std::smatch row2;
  ASSERT_TRUE(std::regex_search(
      three, row2,
      std::regex("<td>2′</td><td>\\(([^,]+), 0, 0\\)</td><td>\\(([^,]+), 0, 0\\)</td>")));
  EXPECT_NEAR(std::stod(row2[1]), (0.25 * 4 + 0.25 * 5) / 6.3, 1e-10);
  EXPECT_NEAR(std::stod(row2[2]), 0.25 * 4 / 6.3, 1e-10);
}

// Each other system gets the paper's two checks, measured on it: the free-floating plant and its
// DEM agree (the bound of the paper's system), the coast keeps momentum and energy.
TEST_F(ReportAnyArm, EachOtherSystemIsCheckedLikeThePapers) {
  const auto summary = nlohmann::json::parse(readFile(a() / "summary.json"));
  const auto& systems = summary.at("systems");
  ASSERT_EQ(systems.size(), 3u);
  const char* names[] = {"three-link", "tilted-axis", "urdf-six-joint"};
  const int links[] = {3, 2, 6};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& s = systems[i];
    EXPECT_EQ(s.at("cases"), nlohmann::json::array({names[i]}));
    EXPECT_EQ(s.at("arm_links"), links[i]);
    EXPECT_EQ(s.at("equivalence_case"), std::string(names[i]) + "-sinusoid");
    EXPECT_LT(s.at("equivalence_max_dq").get<double>(), 1e-8) << names[i];
    EXPECT_LT(s.at("equivalence_max_dee").get<double>(), 1e-8) << names[i];
    EXPECT_LT(s.at("com_drift_max").get<double>(), 1e-9) << names[i];
    EXPECT_LT(s.at("momentum_change_relative").get<double>(), 1e-9) << names[i];
    EXPECT_LT(s.at("energy_change_relative").get<double>(), 1e-9) << names[i];
    for (const char* fig : {"-equivalence.png", "-conservation.svg"})
      EXPECT_TRUE(fs::exists(a() / "systems" / (std::string(names[i]) + fig))) << fig;
  }
}

TEST_F(ReportAnyArm, ScenarioSectionAndFileRunToTheSameTraces) {
  for (const char* c : {"three-link", "tilted-axis", "open-loop-push", "urdf-six-joint"}) {
    const std::string page = readFile(a() / c / "index.html");
    EXPECT_TRUE(contains(page, "<h2>Scenario</h2>")) << c;
    EXPECT_TRUE(contains(page, "href=\"scenario.toml\"")) << c;
    ASSERT_TRUE(fs::exists(a() / c / "scenario.toml")) << c;
  }
  const std::string three = readFile(a() / "three-link" / "index.html");
  for (const char* part : {"<td>ctc: omega, triple pole</td><td>4.5</td><td>rad/s</td>",
                           "<td>duration</td><td>1</td><td>s</td>", "<td>step</td>", "<td>0.8</td>",
                           "<td>free-floating</td>"})
    EXPECT_TRUE(contains(three, part)) << part;
  const fs::path again = spacearm::testing::freshDir("spacearm-any-arm", "again");
  for (const char* c : {"three-link", "tilted-axis", "open-loop-push", "urdf-six-joint"}) {
    const auto r = spacearm::testing::spacearm("run '" + (a() / c / "scenario.toml").string() +
                                               "' --out '" + (again / c).string() + "'");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  for (const char* law : {"pid", "ctc"})
    EXPECT_TRUE(readFile(again / "three-link" / law / "trace.csv") ==
                readFile(a() / "three-link" / law / "trace.csv"))
        << law;
  EXPECT_TRUE(readFile(again / "tilted-axis" / "fsmpid" / "trace.csv") ==
              readFile(a() / "tilted-axis" / "fsmpid" / "trace.csv"));
  // The URDF arm's resolved scenario holds its bodies: the same system, the same trace.
  EXPECT_TRUE(readFile(again / "urdf-six-joint" / "ctc" / "trace.csv") ==
              readFile(a() / "urdf-six-joint" / "ctc" / "trace.csv"));
  EXPECT_TRUE(readFile(again / "open-loop-push" / "trace.csv") ==
              readFile(a() / "open-loop-push" / "open-loop" / "trace.csv"));
}

TEST_F(ReportAnyArm, RerunIsByteIdentical) {
  const auto x = allFiles(a()), y = allFiles(root_ / "b");
  ASSERT_GT(x.size(), 100u);
  ASSERT_EQ(x.size(), y.size());
  for (const auto& [name, bytes] : x) {
    ASSERT_TRUE(y.count(name)) << name;
    EXPECT_TRUE(bytes == y.at(name)) << name << " differs between two runs";
  }
}

}  // namespace
