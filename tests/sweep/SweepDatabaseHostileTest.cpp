// Sweep files a hostile or broken part could be: each refused by file, table, row and column, in
// bounded time; text cells of the CSV never formulas.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "sweep/SweepCsv.h"
#include "sweep/SweepDatabase.h"

namespace spacearm::sweep {
namespace {

namespace fs = std::filesystem;

// A sweep file as spacearm writes it, then `sql` run on it.
fs::path sweepFile(const std::string& name, const std::string& sql = "") {
  const fs::path p = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  fs::remove(p);
  SweepData d;
  d.meta = {{"schema_version", std::to_string(kSweepSchemaVersion)},
            {"scenario_source", "embedded:paper-step"},
            {"controllers", "pid,ctc"},
            {"runs", "2"},
            {"spread", "0.2"},
            {"seed", "11"}};
  d.columns = {{"m0"}, {"iae_2"}};
  d.rows.push_back({0, "pid", 7, {4.0}, {0.1}, true, "", 99, 0.25});
  d.rows.push_back({1, "pid", 8, {3.9}, {std::nullopt}, false, "diverged", 10, 0.5});
  d.rows.push_back({0, "ctc", 9, {4.1}, {0.2}, true, "", 98, 0.25});
  writeSweepDatabase(p, d);
  if (!sql.empty()) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(p.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK)
        << (err ? err : "") << "\n"
        << sql;
    sqlite3_free(err);
    sqlite3_close(db);
  }
  return p;
}

std::string errorOf(const fs::path& p) {
  try {
    readSweepDatabase(p);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepDatabaseHostile, AnEndlessRecursiveViewIsRefusedAtOnce) {
  const std::string endless = "WITH RECURSIVE c(x) AS (SELECT 0 UNION ALL SELECT x + 1 FROM c) ";
  const fs::path runs =
      sweepFile("view-runs.sqlite",
                "DROP TABLE runs; CREATE VIEW runs AS " + endless +
                    "SELECT x AS run, 'pid' AS controller, '0000000000000000' AS seed, 1.0 AS m0, "
                    "1.0 AS iae_2, 'ok' AS status, '' AS reason, 1 AS steps, 0.0 AS wall_s FROM c");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf(runs), runs.string() + ": runs: a view, not a table (spacearm writes a table)");
  const fs::path meta =
      sweepFile("view-meta.sqlite", "ALTER TABLE meta RENAME TO m; CREATE VIEW meta AS " + endless +
                                        "SELECT 'k' || x AS key, 'v' AS value FROM c");
  EXPECT_EQ(errorOf(meta), meta.string() + ": meta: a view, not a table (spacearm writes a table)");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  const fs::path none = sweepFile("no-runs.sqlite", "DROP TABLE runs");
  EXPECT_EQ(errorOf(none),
            none.string() + ": runs: no such table (not a spacearm sweep database?)");
  for (const auto& p : {runs, meta, none}) fs::remove(p);
}

TEST(SweepDatabaseHostile, ANullInMetaIsNamedByTableRowAndColumn) {
  const fs::path p =
      sweepFile("null-meta.sqlite",
                "ALTER TABLE meta RENAME TO old; CREATE TABLE meta (key TEXT, value TEXT); "
                "INSERT INTO meta SELECT key, value FROM old ORDER BY rowid; DROP TABLE old; "
                "UPDATE meta SET value = NULL WHERE key = 'controllers'");
  EXPECT_EQ(errorOf(p), p.string() + ": meta: row 3 (controllers): value: NULL, expected text");
  const fs::path k =
      sweepFile("null-key.sqlite",
                "ALTER TABLE meta RENAME TO old; CREATE TABLE meta (key TEXT, value TEXT); "
                "INSERT INTO meta SELECT key, value FROM old ORDER BY rowid; DROP TABLE old; "
                "INSERT INTO meta VALUES (NULL, 'x')");
  EXPECT_EQ(errorOf(k), k.string() + ": meta: row 9: key: NULL, expected text");
  const fs::path n = sweepFile("number-meta.sqlite",
                               "ALTER TABLE meta RENAME TO old; CREATE TABLE meta (key, value); "
                               "INSERT INTO meta SELECT key, value FROM old ORDER BY rowid; "
                               "DROP TABLE old; UPDATE meta SET value = 2 WHERE key = 'runs'");
  EXPECT_EQ(errorOf(n), n.string() + ": meta: row 4 (runs): value: expected text, got an integer");
  const fs::path twice =
      sweepFile("twice-meta.sqlite",
                "ALTER TABLE meta RENAME TO old; CREATE TABLE meta (key TEXT, value TEXT); "
                "INSERT INTO meta SELECT key, value FROM old ORDER BY rowid; DROP TABLE old; "
                "INSERT INTO meta VALUES ('runs', '1')");
  EXPECT_EQ(errorOf(twice), twice.string() + ": meta: row 9: key: \"runs\" is there twice");
  for (const auto& f : {p, k, n, twice}) fs::remove(f);
}

TEST(SweepDatabaseHostile, GarbageSeedsStepsAndNumbersAreRefused) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"UPDATE runs SET seed = 'zz' WHERE run = 1 AND controller = 'pid'",
       ": runs: row 2 (run 1 of pid): seed: \"zz\" is not 16 hexadecimal digits"},
      {"UPDATE runs SET steps = 'many' WHERE run = 0 AND controller = 'ctc'",
       ": runs: row 3 (run 0 of ctc): steps: expected an integer, got text"},
      {"UPDATE runs SET steps = -4 WHERE run = 0 AND controller = 'ctc'",
       ": runs: row 3 (run 0 of ctc): steps: -4, expected a count >= 0"},
      {"UPDATE runs SET m0 = 'heavy' WHERE run = 0 AND controller = 'pid'",
       ": runs: row 1 (run 0 of pid): m0: expected a number, got text"},
      {"UPDATE runs SET m0 = NULL WHERE run = 0 AND controller = 'pid'",
       ": runs: row 1 (run 0 of pid): m0: NULL, expected a number"},
      {"UPDATE runs SET wall_s = 9e999 WHERE run = 0 AND controller = 'pid'",
       ": runs: row 1 (run 0 of pid): wall_s: inf, expected a finite number"},
      {"UPDATE runs SET run = 5 WHERE run = 0 AND controller = 'pid'",
       ": runs: row 1: run: 5 is not a run of 0 to 1"},
      {"CREATE TABLE r AS SELECT * FROM runs; DROP TABLE runs; ALTER TABLE r RENAME TO runs; "
       "INSERT INTO runs SELECT * FROM runs WHERE run = 0 AND controller = 'pid'",
       ": runs: row 4: run 0 of pid is there twice"},
      {"UPDATE runs SET controller = 'lqr' WHERE run = 0 AND controller = 'ctc'",
       ": runs: row 3: controller: \"lqr\" is not one of the meta's controllers"},
      {"UPDATE runs SET status = 'fine' WHERE run = 0 AND controller = 'ctc'",
       ": runs: row 3 (run 0 of ctc): status: \"fine\" is not ok or failed"},
      {"UPDATE meta SET value = '0x10' WHERE key = 'runs'",
       ": meta: runs: \"0x10\" is not a whole number from 1 to 100000"},
      {"UPDATE meta SET value = '-1' WHERE key = 'seed'",
       ": meta: seed: \"-1\" is not a whole number from 0 to 9007199254740992"},
      {"UPDATE meta SET value = 'pid,pid' WHERE key = 'controllers'",
       ": meta: controllers: \"pid\" is named twice"},
      {"UPDATE meta SET value = 'm0,$(id)' WHERE key = 'draw_columns'",
       ": meta: draw_columns: \"$(id)\" is not a name (letters, digits, _)"}};
  for (const auto& [sql, what] : cases) {
    const fs::path p = sweepFile("garbage.sqlite", sql);
    EXPECT_EQ(errorOf(p), p.string() + what) << sql;
    fs::remove(p);
  }
}

TEST(SweepDatabaseHostile, ASpreadThatIsNoNumberIsRefused) {
  for (const std::string spread : {"0.2; touch pwned", "nan", "1.5", " 0.2", "0.2 "}) {
    const fs::path p =
        sweepFile("spread.sqlite", "UPDATE meta SET value = '" + spread + "' WHERE key = 'spread'");
    EXPECT_EQ(errorOf(p),
              p.string() + ": meta: spread: \"" + spread + "\" is not a number from 0 to 0.95");
    fs::remove(p);
  }
}

TEST(SweepDatabaseHostile, AVirtualTableOrAPipeOrADirectoryIsNotRead) {
  const fs::path fifo = fs::temp_directory_path() / ("fifo-" + std::to_string(::getpid()));
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo),
            fifo.string() + ": is a pipe (FIFO), not a regular file; refusing to read it");
  fs::remove(fifo);
  EXPECT_EQ(errorOf(fs::temp_directory_path()),
            fs::temp_directory_path().string() +
                ": is a folder, not a regular file; refusing to read it");
  // The fts5 module is in Debian's SQLite: a virtual table reports type 'table'.
  const fs::path v = sweepFile("virtual.sqlite",
                               "DROP TABLE meta; CREATE VIRTUAL TABLE meta USING fts5(key, value)");
  EXPECT_EQ(errorOf(v),
            v.string() + ": meta: a virtual table, not a table (spacearm writes a table)");
  fs::remove(v);
}

TEST(SweepDatabaseHostile, TextCellsOfTheCsvAreNeverFormulas) {
  SweepData d;
  d.meta = {{"schema_version", "1"}, {"controllers", "pid"}, {"runs", "2"}};
  d.columns = {{"m0"}, {"iae_2"}};
  d.rows.push_back({0, "pid", 1, {-1.5}, {-0.25}, false, "=HYPERLINK(\"http://x\",\"y\")", 3, 0.5});
  d.rows.push_back({1, "pid", 2, {1}, {1}, false, "@SUM(A1)", 3, 0.5});
  EXPECT_EQ(
      runsCsv(d),
      "run,controller,seed,m0,iae_2,status,reason,steps,wall_s\n"
      "0,pid,0000000000000001,-1.5,-0.25,failed,\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\",3,"
      "0.5\n"
      "1,pid,0000000000000002,1,1,failed,'@SUM(A1),3,0.5\n");
}

}  // namespace
}  // namespace spacearm::sweep
