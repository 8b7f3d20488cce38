// The sweep page from made-up rows: outliers drawn, worst runs in order with their commands,
// failed runs listed, nothing but the rows and the meta table in it.
#include <gtest/gtest.h>

#include <map>

#include "graphics/plot/Output.h"
#include "report/pages/SweepPage.h"

namespace spacearm::report {
namespace {

sweep::SweepData rows() {
  sweep::SweepData d;
  d.meta = {{"schema_version", "1"},
            {"scenario_name", "step"},
            {"scenario_source", "embedded:paper-step"},
            {"controllers", "fsmpid,pid"},
            {"runs", "12"},
            {"spread", "0.2"},
            {"seed", "5"},
            {"parameters", "mass"},
            {"distribution", "uniform"},
            {"shard", "all"}};
  d.columns = {{"m0"}, {"iae_2", "iae_3", "overshoot_pct_2", "chattering"}};
  for (long k = 0; k < 12; ++k) {
    // fsmpid's run 7 is far out; pid's run 3 failed.
    const double iae = k == 7 ? 9.0 : 1.0 + 0.01 * k;
    d.rows.push_back({k, "fsmpid", 0, {4.0}, {iae, 0.5, 20.0, 1.0}, true, "", 10, 0.1 * k});
    const bool ok = k != 3;
    d.rows.push_back({k,
                      "pid",
                      0,
                      {4.0},
                      {ok ? std::optional<double>(2.0 + 0.02 * k) : std::nullopt, std::nullopt,
                       std::nullopt, std::nullopt},
                      ok,
                      ok ? "" : "diverged <here>",
                      10,
                      0.2});
  }
  sweep::sortRows(d);
  return d;
}

TEST(SweepPage, IaeIsSummedOverTheJointsAndMissingValuesAreLeftOut) {
  const sweep::SweepData d = rows();
  const SweepMetric& iae = sweepPageMetrics().front();
  EXPECT_DOUBLE_EQ(*sweepMetricValue(d, d.rows[7], iae), 9.5);
  const sweep::RunRow& failed = d.rows[12 + 3];
  ASSERT_EQ(failed.controller, "pid");
  EXPECT_FALSE(sweepMetricValue(d, failed, iae));
}

TEST(SweepPage, TheBoxPlotDrawsTheOutlierAsADot) {
  const graphics::plot::Figure f = sweepMetricFigure(rows(), sweepPageMetrics().front());
  ASSERT_EQ(f.panels.size(), 2u);
  const graphics::plot::Panel& box = f.panels[0];
  ASSERT_EQ(box.points.size(), 1u);  // pid has none
  EXPECT_EQ(box.points[0].y, std::vector<double>{9.5});
  EXPECT_EQ(box.points[0].x, std::vector<double>{0});
  EXPECT_EQ(f.panels[1].lines.size(), 2u);  // an ECDF per controller
  EXPECT_EQ(f.panels[1].lines[1].y.back(), 1.0);
  EXPECT_EQ(f.panels[1].lines[1].x.size(), 2u * 11);  // pid's 11 runs that did not fail
}

TEST(SweepPage, ThePageListsTheWorstAndTheFailedRunsWithTheirCommands) {
  const graphics::plot::Fonts fonts;
  std::map<std::string, std::string> files;
  const std::string html = writeSweepPage(
      rows(), fonts,
      [&](const std::filesystem::path& p, const std::string& bytes) { files[p] = bytes; });
  EXPECT_TRUE(files.count("iae.png") && files.count("iae.svg"));
  EXPECT_TRUE(files.count("chattering.png"));
  EXPECT_FALSE(files.count("recovery_time_s.png"));  // no run has one: a note instead
  EXPECT_NE(html.find("recovery time (s): no run has a value"), std::string::npos);
  EXPECT_NE(html.find("spacearm sweep paper-step --spread 0.2 --seed 5 --runs 12 --only-run 7 "
                      "--controller fsmpid"),
            std::string::npos);
  // The worst first: run 7, then run 11.
  EXPECT_LT(html.find("--only-run 7 --controller fsmpid"),
            html.find("--only-run 11 --controller fsmpid"));
  EXPECT_NE(html.find("diverged &lt;here&gt;"), std::string::npos);
  EXPECT_NE(html.find("--only-run 3 --controller pid"), std::string::npos);
  // Wall times change nothing.
  sweep::SweepData other = rows();
  for (auto& r : other.rows) r.wall_s += 1;
  EXPECT_EQ(writeSweepPage(other, fonts, [](const auto&, const auto&) {}), html);
}

TEST(SweepPage, EveryValueOfARerunCommandIsOneShellWord) {
  // As a library caller could pass them, unchecked: the command still runs only spacearm.
  sweep::SweepData d = rows();
  for (auto& [k, v] : d.meta) {
    if (k == "spread") v = "0.2; touch pwned";
    if (k == "scenario_source") v = "my case's.toml";
    if (k == "seed") v = "$(id)";
  }
  EXPECT_EQ(rerunCommand(d, "pid", 3),
            "spacearm sweep 'my case'\\''s.toml' --spread '0.2; touch pwned' --seed '$(id)' --runs "
            "12 --only-run 3 --controller pid");
  EXPECT_EQ(rerunCommand(rows(), "-x", 3).substr(71), "--controller '-x'");
}

}  // namespace
}  // namespace spacearm::report
