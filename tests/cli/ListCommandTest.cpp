// `spacearm list` against the program's own tables: the embedded scenarios, the controller
// factory, the figure registry and the metric catalogue (and that catalogue against metrics.json).
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli/Spacearm.h"
#include "control/ControllerFactory.h"
#include "report/MetricsJson.h"
#include "report/figures/RunFigureRegistry.h"
#include "scenario/EmbeddedScenarios.h"
#include "sim/MetricCatalog.h"

namespace {

using spacearm::testing::Result;
using spacearm::testing::spacearm;

// The lines of one section's rows ("  NAME  rest"), split into name and rest.
std::vector<std::pair<std::string, std::string>> rowsOf(const std::string& section) {
  const Result r = spacearm("list " + section);
  EXPECT_EQ(r.status, 0) << r.out;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);  // the heading
  std::vector<std::pair<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    EXPECT_EQ(line.rfind("  ", 0), 0u) << line;
    const std::size_t end = line.find(' ', 2);
    const std::string name = line.substr(2, end == std::string::npos ? end : end - 2);
    const std::size_t rest =
        line.find_first_not_of(' ', end == std::string::npos ? line.size() : end);
    rows.push_back({name, rest == std::string::npos ? "" : line.substr(rest)});
  }
  return rows;
}

TEST(ListCommand, CasesAreTheEmbeddedScenariosWithTheirDescriptions) {
  const auto rows = rowsOf("cases");
  const auto& embedded = spacearm::scenario::embeddedScenarios();
  ASSERT_EQ(rows.size(), embedded.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].first, embedded[i].name);
    EXPECT_EQ(rows[i].second, spacearm::scenario::embeddedScenario(embedded[i].name).description);
    EXPECT_FALSE(rows[i].second.empty()) << rows[i].first;
  }
}

TEST(ListCommand, ControllersAreTheFactorysAndOpenLoop) {
  const auto rows = rowsOf("controllers");
  const auto kinds = spacearm::control::controllerKinds();
  ASSERT_EQ(rows.size(), kinds.size() + 1);
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(rows[i].first, spacearm::control::nameOf(kinds[i]));
    EXPECT_EQ(rows[i].second, spacearm::control::traitsOf(kinds[i]).description);
    EXPECT_FALSE(rows[i].second.empty()) << rows[i].first;
  }
  EXPECT_EQ(rows.back().first, "open-loop");
}

TEST(ListCommand, FiguresAreTheRegistrys) {
  const auto rows = rowsOf("figures");
  const auto& registry = spacearm::report::runFigureRegistry();
  ASSERT_EQ(rows.size(), registry.size());
  std::set<std::string> names;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].first, registry[i].name);
    EXPECT_NE(rows[i].second.find(registry[i].description), std::string::npos);
    names.insert(rows[i].first);
  }
  EXPECT_EQ(names.size(), rows.size());  // no name twice
  // The paper's eight figures are there by the report's file names.
  for (const char* paper :
       {"fig08-gains", "fig09-trajectory", "fig10-error", "fig11-torque", "fig12-sliding-surface",
        "fig13-lyapunov", "fig14-lyapunov-rate", "fig15-disturbance"})
    EXPECT_EQ(names.count(paper), 1u) << paper;
}

TEST(ListCommand, MetricsAreTheCataloguesWithUnits) {
  const auto rows = rowsOf("metrics");
  auto catalog = spacearm::sim::metricCatalog();
  for (const auto* more :
       {&spacearm::sim::trackingMetricCatalog(), &spacearm::sim::limitMetricCatalog(),
        &spacearm::sim::taskMetricCatalog()})
    for (const auto& e : *more) catalog.push_back(e);
  ASSERT_EQ(rows.size(), catalog.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].first, catalog[i].key);
    const std::string unit = *catalog[i].unit ? catalog[i].unit : "1";
    EXPECT_NE(rows[i].second.find(std::string(catalog[i].name) + " (" + unit +
                                  "): " + catalog[i].definition),
              std::string::npos)
        << rows[i].second;
  }
}

TEST(ListCommand, EveryCatalogueMetricIsDefinedInTheDocs) {
  // docs/metrics.md holds the full definitions, a table row per key under "## Per joint" and
  // "## Per run": none missing, none extra (its model-section measures have their own section).
  std::ifstream f(std::string(SPACEARM_DOCS_DIR) + "/metrics.md");
  ASSERT_TRUE(f) << SPACEARM_DOCS_DIR;
  std::set<std::string> documented;
  bool run_metrics = false;
  for (std::string line; std::getline(f, line);) {
    if (line.rfind("## ", 0) == 0) run_metrics = line.rfind("## Per ", 0) == 0;
    if (run_metrics && line.rfind("| `", 0) == 0)
      documented.insert(line.substr(3, line.find('`', 3) - 3));
  }
  std::set<std::string> catalogued;
  for (const auto& m : spacearm::sim::metricCatalog()) catalogued.insert(m.key);
  EXPECT_EQ(documented, catalogued);
}

TEST(ListCommand, EverySectionWithoutAnArgument) {
  const Result all = spacearm("list");
  ASSERT_EQ(all.status, 0);
  std::string joined;
  for (const char* s : {"cases", "controllers", "figures", "metrics"})
    joined += (joined.empty() ? "" : "\n") + spacearm(std::string("list ") + s).out;
  EXPECT_EQ(all.out, joined);
  EXPECT_EQ(spacearm("list widgets").status, 2);
}

// Every key metrics.json writes (per joint and per run, with every optional metric set) is in
// the catalogue, and every catalogue key is written.
TEST(MetricCatalog, HoldsEveryKeyOfMetricsJson) {
  spacearm::sim::RunMetrics m;
  spacearm::sim::JointMetrics j;
  j.overshoot_pct = 1;
  j.settling_time_s = 2;
  j.steady_state_error_tail = 3;
  m.joints = {j, j};
  m.disturbance_peak = 4;
  m.recovery_time_s = 5;
  m.dV_rising_share = 0.5;
  m.dVM_rising_share = 0.25;
  const nlohmann::json out = spacearm::report::metricsJson("c", "fsmpid", true, "", m);
  std::set<std::string> written, joint_keys;
  for (const auto& [key, v] : out.items()) {
    if (key == "case" || key == "controller" || key == "ok" || key == "joints") continue;
    written.insert(key);
    EXPECT_TRUE(v.is_number()) << key;
  }
  ASSERT_EQ(out["joints"].size(), 2u);
  for (const auto& [key, v] : out["joints"]["2"].items()) {
    joint_keys.insert(key);
    EXPECT_TRUE(v.is_number()) << key;
  }
  std::set<std::string> catalog_run, catalog_joint;
  for (const auto& e : spacearm::sim::metricCatalog())
    (e.per_joint ? catalog_joint : catalog_run).insert(e.key);
  EXPECT_EQ(written, catalog_run);
  EXPECT_EQ(joint_keys, catalog_joint);
  EXPECT_EQ(spacearm::sim::findMetric("iae")->unit, std::string("rad s"));
  EXPECT_EQ(spacearm::sim::findMetric("nothing"), nullptr);
}

}  // namespace
