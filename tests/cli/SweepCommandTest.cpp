// `spacearm sweep` and `merge` through the real executable, on the 1 s sweep case.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "cli/Spacearm.h"
#include "sweep/SweepCsv.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::testing {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/sweep-case.toml";

std::size_t column(const sweep::SweepData& d, const std::string& name) {
  const auto it = std::find(d.columns.metrics.begin(), d.columns.metrics.end(), name);
  EXPECT_NE(it, d.columns.metrics.end()) << name;
  return static_cast<std::size_t>(it - d.columns.metrics.begin());
}

const sweep::RunRow& rowOf(const sweep::SweepData& d, const std::string& controller, long k) {
  for (const auto& r : d.rows)
    if (r.controller == controller && r.run == k) return r;
  throw std::runtime_error("no row " + controller + " " + std::to_string(k));
}

TEST(SweepCommand, WritesTheDatabasePageAndACsvOfTheSameRows) {
  const fs::path dir = freshDir("sweep", "csv");
  const Result r = spacearm("sweep '" + kCase + "' --out '" + (dir / "out").string() +
                            "' --format csv --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r, "sweep-case: 16 runs (2 controllers), 0 failed")) << r.out;
  const sweep::SweepData d = sweep::readSweepDatabase(dir / "out/sweep.sqlite");
  ASSERT_EQ(d.rows.size(), 16u);
  EXPECT_EQ(readFile(dir / "out/runs.csv"), sweep::runsCsv(d));
  // The CSV's header is the table's columns in the table's order.
  const std::string csv = readFile(dir / "out/runs.csv");
  std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("run,controller,seed,m0,m1,m2,I0_zz,", 0), 0u) << header;
  EXPECT_NE(header.find(",iae_2,iae_3,"), std::string::npos);
  EXPECT_NE(header.find(",status,reason,steps,wall_s"), std::string::npos);
  // Every value of a row: the shortest digits that read back as the database's double.
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  const sweep::RunRow& first = d.rows.front();
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 3 + d.columns.draws.size() + d.columns.metrics.size() + 4);
  EXPECT_EQ(fields[0], "0");
  EXPECT_EQ(fields[1], "fsmpid");
  for (std::size_t i = 0; i < d.columns.draws.size(); ++i)
    EXPECT_EQ(std::stod(fields[3 + i]), first.draws[i]) << d.columns.draws[i];
  const std::size_t iae = column(d, "iae_2");
  EXPECT_EQ(std::stod(fields[3 + d.columns.draws.size() + iae]), *first.metrics[iae]);
  // The page and its figures.
  EXPECT_TRUE(fs::exists(dir / "out/index.html"));
  for (const char* f : {"iae", "overshoot_pct", "peak_torque", "chattering", "base_rotation_max"})
    EXPECT_TRUE(fs::exists(dir / "out" / (std::string(f) + ".png"))) << f;
  // No run recovers from the disturbance within 1 s: no figure, a note in its place.
  EXPECT_FALSE(fs::exists(dir / "out/recovery_time_s.png"));
  EXPECT_NE(readFile(dir / "out/index.html").find("recovery time (s): no run has a value"),
            std::string::npos);
  // The meta table says what was swept.
  EXPECT_EQ(sweep::metaValue(d.meta, "seed", "db"), "11");
  EXPECT_EQ(sweep::metaValue(d.meta, "spread", "db"), "0.3");
  EXPECT_EQ(sweep::metaValue(d.meta, "runs", "db"), "8");
  EXPECT_EQ(sweep::metaValue(d.meta, "shard", "db"), "all");
  fs::remove_all(dir);
}

TEST(SweepCommand, OnlyRunGivesTheSameMetricsAsItsRowInTheSweep) {
  const fs::path dir = freshDir("sweep", "only");
  ASSERT_EQ(spacearm("sweep '" + kCase + "' --out '" + (dir / "s").string() + "' -q").status, 0);
  const sweep::SweepData d = sweep::readSweepDatabase(dir / "s/sweep.sqlite");
  const Result r = spacearm("sweep '" + kCase + "' --only-run 5 --controller pid --out '" +
                            (dir / "r5").string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
  const sweep::RunRow& row = rowOf(d, "pid", 5);
  EXPECT_EQ(j["run"], 5);
  EXPECT_EQ(j["controller"], "pid");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["steps"], row.steps);
  for (std::size_t i = 0; i < d.columns.draws.size(); ++i)
    EXPECT_EQ(j[d.columns.draws[i]].get<double>(), row.draws[i]) << d.columns.draws[i];
  for (std::size_t i = 0; i < d.columns.metrics.size(); ++i) {
    const auto& v = j[d.columns.metrics[i]];
    if (row.metrics[i])
      EXPECT_EQ(v.get<double>(), *row.metrics[i]) << d.columns.metrics[i];
    else
      EXPECT_TRUE(v.is_null()) << d.columns.metrics[i];
  }
  // The run's folder, as `run` writes one: its metrics.json has the row's IAE.
  const nlohmann::json m = nlohmann::json::parse(readFile(dir / "r5/pid/metrics.json"));
  EXPECT_EQ(m["joints"]["2"]["iae"].get<double>(), *row.metrics[column(d, "iae_2")]);
  EXPECT_TRUE(fs::exists(dir / "r5/pid/trace.csv"));
  EXPECT_TRUE(fs::exists(dir / "r5/scenario.toml"));
  // The drawn scenario, run by `run`, is that run again.
  const Result again = spacearm("run '" + (dir / "r5/scenario.toml").string() + "' --out '" +
                                (dir / "again").string() + "' -q");
  ASSERT_EQ(again.status, 0) << again.out;
  const nlohmann::json a = nlohmann::json::parse(readFile(dir / "again/pid/metrics.json"));
  EXPECT_EQ(a["joints"]["3"]["peak_torque"].get<double>(),
            *row.metrics[column(d, "peak_torque_3")]);
  EXPECT_EQ(a["chattering"].get<double>(), *row.metrics[column(d, "chattering")]);
  // Without --controller: a line per controller.
  const Result both = spacearm("sweep '" + kCase + "' --only-run 2");
  ASSERT_EQ(both.status, 0) << both.out;
  EXPECT_EQ(std::count(both.out.begin(), both.out.end(), '\n'), 2);
  EXPECT_TRUE(has(both, "\"controller\":\"fsmpid\"") && has(both, "\"controller\":\"pid\""));
  fs::remove_all(dir);
}

TEST(SweepCommand, AFailedRunIsRecordedAndTheSweepGoesOn) {
  // The run that needs the most integrator steps fails when max_steps is set below its count
  // and above every other run's: the first sweep measures the counts.
  const fs::path dir = freshDir("sweep", "failed");
  ASSERT_EQ(spacearm("sweep '" + kCase + "' --out '" + (dir / "a").string() + "' -q").status, 0);
  const sweep::SweepData a = sweep::readSweepDatabase(dir / "a/sweep.sqlite");
  std::vector<long> steps;
  for (const auto& r : a.rows) steps.push_back(r.steps);
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  ASSERT_GE(steps.size(), 2u);
  const long limit = (steps[steps.size() - 1] + steps[steps.size() - 2]) / 2;
  std::string text = readFile(kCase);
  text = std::regex_replace(text, std::regex("accuracy = 1e-8"),
                            "accuracy = 1e-8\nmax_steps = " + std::to_string(limit));
  const fs::path limited = dir / "limited.toml";
  std::ofstream(limited) << text;
  const Result r =
      spacearm("sweep '" + limited.string() + "' --out '" + (dir / "b").string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const sweep::SweepData b = sweep::readSweepDatabase(dir / "b/sweep.sqlite");
  ASSERT_EQ(b.rows.size(), a.rows.size());
  long failed = 0;
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    const bool should_fail = a.rows[i].steps > limit;
    EXPECT_EQ(b.rows[i].ok, !should_fail) << b.rows[i].controller << " " << b.rows[i].run;
    if (should_fail) {
      ++failed;
      EXPECT_NE(b.rows[i].reason.find("max_steps"), std::string::npos) << b.rows[i].reason;
      for (const auto& m : b.rows[i].metrics) EXPECT_FALSE(m);
      // On the page, with its reason and the command that reruns it.
      const std::string page = readFile(dir / "b/index.html");
      EXPECT_NE(page.find("--only-run " + std::to_string(b.rows[i].run) + " --controller " +
                          b.rows[i].controller),
                std::string::npos);
      EXPECT_NE(page.find("integrator steps (max_steps"), std::string::npos);
    } else {
      EXPECT_EQ(b.rows[i].metrics, a.rows[i].metrics);
    }
  }
  EXPECT_GE(failed, 1);
  EXPECT_LT(failed, static_cast<long>(b.rows.size()));
  EXPECT_TRUE(has(r, std::to_string(failed) + " failed")) << r.out;
  fs::remove_all(dir);
}

TEST(SweepCommand, BadSweepInputIsALocatedErrorAndLeavesTheOutputAlone) {
  const fs::path dir = freshDir("sweep", "bad");
  const fs::path out = dir / "out";
  ASSERT_EQ(spacearm("sweep '" + kCase + "' --runs 2 --out '" + out.string() + "' -q").status, 0);
  const auto before = treeOf(out);
  std::string text = readFile(kCase);
  text = std::regex_replace(text, std::regex("spread = 0.3"), "spread = 1.5");
  const fs::path bad = dir / "bad.toml";
  std::ofstream(bad) << text;
  const Result r = spacearm("sweep '" + bad.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, bad.string() + ":18:10: sweep.spread: must be in [0, 0.95] (got 1.5)"))
      << r.out;
  EXPECT_EQ(treeOf(out), before);
  // The command line's values are checked as well, before anything runs.
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--spread 2", "--spread: must be a number from 0 to 0.95 (got '2')"},
           {"--runs 0", "--runs: must be a whole number from 1 to 100000 (got '0')"},
           {"--seed -3", "--seed: must be a whole number"},
           {"--shard 5/4", "--shard: must be a whole number from 1 to 4 (got '5')"},
           {"--shard 2", "--shard: must be K/N"},
           {"--only-run 8", "--only-run: run 8 is not in the sweep (runs 0 to 7)"},
           {"--controller ctc", "--controller: 'ctc' is not one of the scenario's (fsmpid,pid)"}}) {
    const Result e = spacearm("sweep '" + kCase + "' " + args + " --out '" + out.string() + "'");
    EXPECT_EQ(e.status, 2) << args << "\n" << e.out;
    EXPECT_TRUE(has(e, message)) << args << "\n" << e.out;
  }
  EXPECT_EQ(treeOf(out), before);
  fs::remove_all(dir);
}

TEST(MergeCommand, RefusesMissingAndDuplicateRunsAndPartsOfOtherSweeps) {
  const fs::path dir = freshDir("merge", "refuse");
  auto shard = [&](const std::string& which, const std::string& extra, const std::string& to) {
    ASSERT_EQ(spacearm("sweep '" + kCase + "' --shard " + which + " " + extra + " --out '" +
                       (dir / to).string() + "' -q")
                  .status,
              0);
  };
  shard("1/2", "", "p1");
  shard("2/2", "", "p2");
  shard("2/2", "--seed 12", "other-seed");
  const std::string p1 = (dir / "p1").string(), p2 = (dir / "p2").string();
  const Result ok =
      spacearm("merge '" + p1 + "' '" + p2 + "' --out '" + (dir / "m").string() + "'");
  ASSERT_EQ(ok.status, 0) << ok.out;
  EXPECT_TRUE(has(ok, "sweep-case: 16 runs from 2 parts")) << ok.out;
  // --quiet: nothing at all, from a shard or a merge.
  EXPECT_EQ(
      spacearm("sweep '" + kCase + "' --shard 1/2 --out '" + (dir / "q").string() + "' -q").out,
      "");
  EXPECT_EQ(spacearm("merge '" + p1 + "' '" + p2 + "' --out '" + (dir / "m").string() + "' -q").out,
            "");
  EXPECT_EQ(sweep::readSweepDatabase(dir / "m/sweep.sqlite").rows.size(), 16u);
  const Result missing = spacearm("merge '" + p1 + "' --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(has(missing, p1 + "/sweep.sqlite: runs: missing runs (of 0 to 7) fsmpid: 1, 3, 5, "
                                "7; pid: 1, 3, 5, 7"))
      << missing.out;
  const Result twice = spacearm("merge '" + p1 + "' '" + p2 + "' '" + p1 +
                                "/sweep.sqlite' --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(twice.status, 2);
  EXPECT_TRUE(has(twice, "given twice")) << twice.out;
  // A copy of a part is a duplicate of each of its runs.
  fs::create_directories(dir / "copy");
  fs::copy_file(dir / "p2/sweep.sqlite", dir / "copy/sweep.sqlite");
  const Result dup = spacearm("merge '" + p1 + "' '" + p2 + "' '" + (dir / "copy").string() +
                              "' --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(dup.status, 2);
  EXPECT_TRUE(has(dup, (dir / "copy/sweep.sqlite").string() +
                           ": runs: run 1 of fsmpid is also in " + p2 + "/sweep.sqlite"))
      << dup.out;
  const Result seed = spacearm("merge '" + p1 + "' '" + (dir / "other-seed").string() +
                               "' --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(seed.status, 2);
  EXPECT_TRUE(has(
      seed, "other-seed/sweep.sqlite: meta: seed: \"12\", but " + p1 + "/sweep.sqlite has \"11\""))
      << seed.out;
  EXPECT_FALSE(fs::exists(dir / "x"));
  fs::remove_all(dir);
}

TEST(MergeCommand, AHostilePartIsRefusedAndItsTextNeverRunsAnywhere) {
  const fs::path dir = freshDir("merge", "hostile");
  ASSERT_EQ(spacearm("sweep '" + kCase + "' --out '" + (dir / "p").string() + "' -q").status, 0);
  const sweep::SweepData data = sweep::readSweepDatabase(dir / "p/sweep.sqlite");
  // A reason that a spreadsheet would run as a formula: runs.csv holds it as text.
  sweep::SweepData formula = data;
  formula.rows[0].ok = false;
  formula.rows[0].reason = "=HYPERLINK(\"http://evil\",\"x\")";
  sweep::writeSweepDatabase(dir / "formula.sqlite", formula);
  const Result csv = spacearm("merge '" + (dir / "formula.sqlite").string() + "' --out '" +
                              (dir / "m").string() + "' --format csv -q");
  ASSERT_EQ(csv.status, 0) << csv.out;
  const std::string runs = readFile(dir / "m/runs.csv");
  EXPECT_NE(runs.find(",failed,\"'=HYPERLINK(\"\"http://evil\"\",\"\"x\"\")\","), std::string::npos)
      << runs;
  EXPECT_EQ(runs.find(",=HYPERLINK"), std::string::npos);
  // A spread that is a shell command: refused before anything is written.
  sweep::SweepData spread = data;
  for (auto& [k, v] : spread.meta)
    if (k == "spread") v = "0.2; touch " + (dir / "pwned").string();
  sweep::writeSweepDatabase(dir / "spread.sqlite", spread);
  const Result bad = spacearm("merge '" + (dir / "spread.sqlite").string() + "' --out '" +
                              (dir / "x").string() + "'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "spacearm: " + (dir / "spread.sqlite").string() +
                         ": meta: spread: \"0.2; touch " + (dir / "pwned").string() +
                         "\" is not a number from 0 to 0.95\n");
  EXPECT_FALSE(fs::exists(dir / "x"));
  // A scenario name with terminal escapes is echoed with them escaped.
  sweep::SweepData name = data;
  for (auto& [k, v] : name.meta)
    if (k == "scenario_name") v = "case\x1b]0;owned\x07";
  sweep::writeSweepDatabase(dir / "name.sqlite", name);
  const Result echoed = spacearm("merge '" + (dir / "name.sqlite").string() + "' --out '" +
                                 (dir / "n").string() + "'");
  ASSERT_EQ(echoed.status, 0) << echoed.out;
  EXPECT_EQ(echoed.out.substr(0, 40), "case\\e]0;owned\\x07: 16 runs from 1 parts");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spacearm::testing
