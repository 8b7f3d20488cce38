// The sweep's SQLite file and its CSV: what is written reads back, and bad files are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "sweep/SweepCsv.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::sweep {
namespace {

namespace fs = std::filesystem;

fs::path freshFile(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  fs::remove(p);
  return p;
}

SweepData sample() {
  SweepData d;
  d.meta = {{"schema_version", std::to_string(kSweepSchemaVersion)},
            {"controllers", "pid,ctc"},
            {"runs", "2"}};
  d.columns = {{"m0", "m1"}, {"iae_2", "recovery_time_s"}};
  d.rows.push_back(
      {1, "ctc", 0xffffffffffffffffull, {4.5, 1.0 / 3}, {0.25, std::nullopt}, true, "", 120, 0.5});
  d.rows.push_back({0, "pid", 7, {4.0, 1.1}, {0.1, 2.0}, true, "", 99, 0.25});
  d.rows.push_back({1,
                    "pid",
                    8,
                    {3.9, 0.9},
                    {std::nullopt, std::nullopt},
                    false,
                    "stopped, \"max_steps\"",
                    1000,
                    0.75});
  return d;
}

TEST(SweepDatabase, WhatIsWrittenReadsBackInTheControllersOrder) {
  const fs::path f = freshFile("sweep-db.sqlite");
  writeSweepDatabase(f, sample());
  const SweepData r = readSweepDatabase(f);
  EXPECT_EQ(r.meta, sample().meta);
  EXPECT_EQ(r.columns.draws, sample().columns.draws);
  EXPECT_EQ(r.columns.metrics, sample().columns.metrics);
  ASSERT_EQ(r.rows.size(), 3u);
  // pid before ctc (the meta's order), then by run.
  EXPECT_EQ(r.rows[0].controller, "pid");
  EXPECT_EQ(r.rows[0].run, 0);
  EXPECT_EQ(r.rows[2].controller, "ctc");
  EXPECT_EQ(r.rows[2].seed, 0xffffffffffffffffull);
  EXPECT_EQ(r.rows[2].draws[1], 1.0 / 3);  // doubles exactly
  EXPECT_EQ(r.rows[2].metrics[1], std::nullopt);
  EXPECT_FALSE(r.rows[1].ok);
  EXPECT_EQ(r.rows[1].reason, "stopped, \"max_steps\"");
  EXPECT_EQ(r.rows[1].steps, 1000);
  EXPECT_EQ(r.rows[1].wall_s, 0.75);
  fs::remove(f);
}

TEST(SweepDatabase, TheCsvHoldsTheTablesColumnsAndValues) {
  SweepData d = sample();
  sortRows(d);
  EXPECT_EQ(runsCsv(d),
            "run,controller,seed,m0,m1,iae_2,recovery_time_s,status,reason,steps,wall_s\n"
            "0,pid,0000000000000007,4,1.1,0.1,2,ok,,99,0.25\n"
            "1,pid,0000000000000008,3.9,0.9,,,failed,\"stopped, \"\"max_steps\"\"\",1000,0.75\n"
            "1,ctc,ffffffffffffffff,4.5,0.3333333333333333,0.25,,ok,,120,0.5\n");
}

TEST(SweepDatabase, AFileThatIsNotASweepIsRefusedByName) {
  const fs::path missing = freshFile("no-such.sqlite");
  try {
    readSweepDatabase(missing);
    ADD_FAILURE();
  } catch (const SweepError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open: No such file or directory");
  }
  const fs::path text = freshFile("not-a-db.sqlite");
  std::ofstream(text) << "hello, this is text\n";
  EXPECT_THROW(readSweepDatabase(text), SweepError);
  fs::remove(text);
  // Another schema version.
  const fs::path old = freshFile("old.sqlite");
  SweepData d = sample();
  d.meta[0].second = "0";
  writeSweepDatabase(old, d);
  try {
    readSweepDatabase(old);
    ADD_FAILURE();
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("schema_version 0"), std::string::npos) << e.what();
  }
  fs::remove(old);
}

}  // namespace
}  // namespace spacearm::sweep
