// The SQLite file of a sweep: one transaction and prepared statements to write it, checked
// column by column when it is read back.
#include "sweep/SweepDatabase.h"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numeric>
#include <set>

#include "base/InputFile.h"
#include "base/JoinedText.h"
#include "scenario/SweepSettings.h"
#include "sim/Trace.h"

namespace spacearm::sweep {

namespace {

// The first and last columns of the runs table; the drawn parameters and the metrics between.
const std::vector<std::string> kLeading = {"run", "controller", "seed"};
const std::vector<std::string> kTrailing = {"status", "reason", "steps", "wall_s"};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  if (s.empty()) return out;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == ',') {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

std::string quotedName(const std::string& name) {
  return "\"" + name + "\"";
}

std::string seedText(std::uint64_t seed) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(seed));
  return buf;
}

struct Closer {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, Closer>;
using Statement = std::unique_ptr<sqlite3_stmt, Closer>;

class Connection {
 public:
  Connection(const std::filesystem::path& path, int flags) : path_(path.string()) {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(path_.c_str(), &raw, flags, nullptr);
    db_.reset(raw);
    if (rc != SQLITE_OK) fail(raw ? sqlite3_errmsg(raw) : "cannot open");
  }
  [[noreturn]] void fail(const std::string& what) const { throw SweepError(path_ + ": " + what); }
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string what = err ? err : "error";
      sqlite3_free(err);
      fail(what);
    }
  }
  Statement prepare(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      fail(sqlite3_errmsg(db_.get()));
    return Statement(s);
  }
  void step(sqlite3_stmt* s) {
    if (sqlite3_step(s) != SQLITE_DONE) fail(sqlite3_errmsg(db_.get()));
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
  }
  void bind(sqlite3_stmt* s, int i, const std::string& text) {
    sqlite3_bind_text(s, i, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  void bind(sqlite3_stmt* s, int i, const std::optional<double>& x) {
    // NaN is no number in SQLite: a metric that is not finite reads back as NULL.
    if (x && !std::isnan(*x))
      sqlite3_bind_double(s, i, *x);
    else
      sqlite3_bind_null(s, i);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  Db db_;
};

}  // namespace

const std::string& metaValue(const SweepMeta& meta, const std::string& key,
                             const std::string& where) {
  for (const auto& [k, v] : meta)
    if (k == key) return v;
  throw SweepError(where + ": meta: no \"" + key + "\" entry (not a spacearm sweep database?)");
}

void sortRows(SweepData& data) {
  const auto controllers = split(metaValue(data.meta, "controllers", "sweep"));
  auto rank = [&](const std::string& c) {
    return std::find(controllers.begin(), controllers.end(), c) - controllers.begin();
  };
  std::stable_sort(data.rows.begin(), data.rows.end(), [&](const RunRow& a, const RunRow& b) {
    const auto ra = rank(a.controller), rb = rank(b.controller);
    return ra != rb ? ra < rb : a.run < b.run;
  });
}

void writeSweepDatabase(const std::filesystem::path& path, const SweepData& data) {
  Connection db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.exec("BEGIN");
  db.exec("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  std::string create =
      "CREATE TABLE runs (run INTEGER NOT NULL, controller TEXT NOT NULL, "
      "seed TEXT NOT NULL";
  for (const auto& c : data.columns.draws) create += ", " + quotedName(c) + " REAL";
  for (const auto& c : data.columns.metrics) create += ", " + quotedName(c) + " REAL";
  create +=
      ", status TEXT NOT NULL, reason TEXT NOT NULL, steps INTEGER NOT NULL, "
      "wall_s REAL NOT NULL, "
      "PRIMARY KEY (controller, run))";
  db.exec(create);

  Statement meta = db.prepare("INSERT INTO meta (key, value) VALUES (?1, ?2)");
  SweepMeta rows = data.meta;
  // The columns between the fixed ones, so that a reader tells the drawn from the measured.
  rows.emplace_back("draw_columns", base::joined(data.columns.draws, ","));
  rows.emplace_back("metric_columns", base::joined(data.columns.metrics, ","));
  for (const auto& [k, v] : rows) {
    db.bind(meta.get(), 1, k);
    db.bind(meta.get(), 2, v);
    db.step(meta.get());
  }

  const std::size_t n =
      kLeading.size() + data.columns.draws.size() + data.columns.metrics.size() + kTrailing.size();
  std::vector<std::size_t> places(n);
  std::iota(places.begin(), places.end(), 1);
  const std::string insert =
      "INSERT INTO runs VALUES (" +
      base::joined(places, ", ", [](std::size_t i) { return "?" + std::to_string(i); }) + ")";
  Statement run = db.prepare(insert);
  for (const RunRow& r : data.rows) {
    int i = 1;
    sqlite3_bind_int64(run.get(), i++, r.run);
    db.bind(run.get(), i++, r.controller);
    db.bind(run.get(), i++, seedText(r.seed));
    for (double x : r.draws) db.bind(run.get(), i++, std::optional<double>(x));
    for (const auto& x : r.metrics) db.bind(run.get(), i++, x);
    db.bind(run.get(), i++, std::string(r.ok ? "ok" : "failed"));
    db.bind(run.get(), i++, r.reason);
    sqlite3_bind_int64(run.get(), i++, r.steps);
    sqlite3_bind_double(run.get(), i++, r.wall_s);
    db.step(run.get());
  }
  db.exec("COMMIT");
}

namespace {

// A value of the file's, quoted in a message: cut short, so that a long one does not flood it.
std::string cut(const std::string& s) {
  return s.size() > 60 ? s.substr(0, 60) + "..." : s;
}
std::string shown(const std::string& s) {
  return "\"" + cut(s) + "\"";
}

bool nameLike(const std::string& s, const char* extra) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && !std::strchr(extra, c)) return false;
  return true;
}

// A decimal integer in [lo, hi], digits only (no sign, space or exponent).
bool strictInteger(const std::string& s, unsigned long long lo, unsigned long long hi,
                   unsigned long long& out) {
  if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  out = std::strtoull(s.c_str(), nullptr, 10);
  return out >= lo && out <= hi;
}

// The steps budget of one read (sqlite3_progress_handler is called every kStepsPerCall steps).
struct StepBudget {
  static constexpr int kStepsPerCall = 10000;
  long long left = kMaxSweepReadSteps / kStepsPerCall;
  bool spent = false;
};

int onProgress(void* p) {
  auto* b = static_cast<StepBudget*>(p);
  if (--b->left > 0) return 0;
  b->spent = true;
  return 1;  // interrupts the statement
}

// A connection that reads an untrusted file: read-only, no triggers, views or schema functions,
// small limits on strings, statements and attachments, and the steps budget.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : where_(path.string()) {
    try {
      base::checkInputFile(path, kMaxSweepFileBytes);
    } catch (const base::InputFileError& e) {
      throw SweepError(e.what());
    }
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(where_.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
    db_.reset(raw);
    if (rc != SQLITE_OK) fail(raw ? sqlite3_errmsg(raw) : "cannot open");
    for (int option : {SQLITE_DBCONFIG_DEFENSIVE, SQLITE_DBCONFIG_ENABLE_TRIGGER,
                       SQLITE_DBCONFIG_ENABLE_VIEW, SQLITE_DBCONFIG_TRUSTED_SCHEMA}) {
      const int on = option == SQLITE_DBCONFIG_DEFENSIVE ? 1 : 0;
      sqlite3_db_config(raw, option, on, nullptr);
    }
    sqlite3_limit(raw, SQLITE_LIMIT_LENGTH, 1 << 20);
    sqlite3_limit(raw, SQLITE_LIMIT_SQL_LENGTH, 1 << 16);
    sqlite3_limit(raw, SQLITE_LIMIT_EXPR_DEPTH, 64);
    sqlite3_limit(raw, SQLITE_LIMIT_COMPOUND_SELECT, 4);
    sqlite3_limit(raw, SQLITE_LIMIT_VDBE_OP, 100000);
    sqlite3_limit(raw, SQLITE_LIMIT_ATTACHED, 0);
    sqlite3_limit(raw, SQLITE_LIMIT_TRIGGER_DEPTH, 1);
    sqlite3_progress_handler(raw, StepBudget::kStepsPerCall, onProgress, &budget_);
  }
  [[noreturn]] void fail(const std::string& what) const { throw SweepError(where_ + ": " + what); }
  [[noreturn]] void failSqlite() const {
    if (budget_.spent)
      fail("reading took over " + std::to_string(kMaxSweepReadSteps) +
           " SQLite steps; not a sweep spacearm wrote");
    fail(sqlite3_errmsg(db_.get()));
  }
  Statement prepare(const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &st, nullptr) != SQLITE_OK) failSqlite();
    return Statement(st);
  }
  // SQLITE_ROW (true) or SQLITE_DONE (false); anything else fails.
  bool step(sqlite3_stmt* st) {
    const int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) failSqlite();
    return false;
  }
  // `meta` and `runs` as plain tables: a view could be endless, a virtual table anything.
  void requireTable(const std::string& name) {
    Statement st = prepare("SELECT type, sql FROM sqlite_master WHERE lower(name) = ?1");
    sqlite3_bind_text(st.get(), 1, name.c_str(), -1, SQLITE_TRANSIENT);
    if (!step(st.get())) fail(name + ": no such table (not a spacearm sweep database?)");
    const auto* type = reinterpret_cast<const char*>(sqlite3_column_text(st.get(), 0));
    const auto* sql = reinterpret_cast<const char*>(sqlite3_column_text(st.get(), 1));
    const std::string t = type ? type : "", q = sql ? sql : "";
    if (t != "table" || q.rfind("CREATE TABLE ", 0) != 0)
      fail(name + ": " + (t == "table" ? std::string("a virtual table") : "a " + t) +
           ", not a table (spacearm writes a table)");
  }
  const std::string& where() const { return where_; }

 private:
  std::string where_;
  Db db_;
  StepBudget budget_;
};

const char* typeName(int type) {
  switch (type) {
    case SQLITE_INTEGER:
      return "an integer";
    case SQLITE_FLOAT:
      return "a real";
    case SQLITE_TEXT:
      return "text";
    case SQLITE_BLOB:
      return "a blob";
    default:
      return "NULL";
  }
}

// One row's cells, each read as the type spacearm writes; `at` names the table and row.
class Cells {
 public:
  Cells(const Reader& db, sqlite3_stmt* st, std::string at)
      : db_(&db), st_(st), at_(std::move(at)) {}
  [[noreturn]] void fail(int i, const std::string& what) const {
    db_->fail(at_ + ": " + sqlite3_column_name(st_, i) + ": " + what);
  }
  int type(int i) const { return sqlite3_column_type(st_, i); }
  [[noreturn]] void wrongType(int i, const char* expected) const {
    fail(i, type(i) == SQLITE_NULL
                ? std::string("NULL, expected ") + expected
                : std::string("expected ") + expected + ", got " + typeName(type(i)));
  }
  std::string text(int i) const {
    if (type(i) != SQLITE_TEXT) wrongType(i, "text");
    const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(st_, i));
    const auto n = static_cast<std::size_t>(sqlite3_column_bytes(st_, i));
    if (n > kMaxSweepText)
      fail(i, std::to_string(n) + " bytes of text, over the " + std::to_string(kMaxSweepText));
    std::string s(t, n);
    if (s.find('\0') != std::string::npos) fail(i, "text holding a NUL byte");
    return s;
  }
  long long integer(int i) const {
    if (type(i) != SQLITE_INTEGER) wrongType(i, "an integer");
    return sqlite3_column_int64(st_, i);
  }
  // A REAL column: SQLite may keep a whole number as an integer. NULL is none.
  std::optional<double> number(int i) const {
    if (type(i) == SQLITE_NULL) return std::nullopt;
    if (type(i) != SQLITE_FLOAT && type(i) != SQLITE_INTEGER) wrongType(i, "a number");
    return sqlite3_column_double(st_, i);
  }
  double finite(int i) const {
    const std::optional<double> x = number(i);
    if (!x) wrongType(i, "a number");
    if (!std::isfinite(*x)) fail(i, sim::formatNumber(*x) + ", expected a finite number");
    return *x;
  }

 private:
  const Reader* db_;
  sqlite3_stmt* st_;
  std::string at_;
};

// A comma list of names, each checked, none twice.
std::vector<std::string> names(const Reader& db, const std::string& key, const std::string& value,
                               const char* extra) {
  std::vector<std::string> out = split(value);
  for (const auto& n : out) {
    if (!nameLike(n, extra))
      db.fail("meta: " + key + ": " + shown(n) + " is not a name (letters, digits, " + extra + ")");
    if (std::count(out.begin(), out.end(), n) > 1)
      db.fail("meta: " + key + ": " + shown(n) + " is named twice");
  }
  return out;
}

void checkMeta(const Reader& db, const SweepMeta& meta, SweepColumns& columns,
               std::vector<std::string>& controllers, long& runs) {
  const std::string& where = db.where();
  const std::string version = metaValue(meta, "schema_version", where);
  if (version != std::to_string(kSweepSchemaVersion))
    db.fail("meta: schema_version " + cut(version) + ", this spacearm reads " +
            std::to_string(kSweepSchemaVersion));
  controllers = names(db, "controllers", metaValue(meta, "controllers", where), "_-");
  if (controllers.empty() || controllers.size() > kMaxSweepControllers)
    db.fail("meta: controllers: " + std::to_string(controllers.size()) +
            " of them, expected 1 to " + std::to_string(kMaxSweepControllers));
  unsigned long long n = 0;
  const std::string& runs_text = metaValue(meta, "runs", where);
  if (!strictInteger(runs_text, 1, scenario::kMaxSweepRuns, n))
    db.fail("meta: runs: " + shown(runs_text) + " is not a whole number from 1 to " +
            std::to_string(scenario::kMaxSweepRuns));
  runs = static_cast<long>(n);
  columns.draws = names(db, "draw_columns", metaValue(meta, "draw_columns", where), "_");
  columns.metrics = names(db, "metric_columns", metaValue(meta, "metric_columns", where), "_");
  // The keys a sweep's page and rerun commands use, when there (a test's file may lack them).
  for (const auto& [key, value] : meta) {
    if (key == "spread") {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (value.empty() || end != value.c_str() + value.size() || std::isspace(value[0]) ||
          !(x >= 0 && x <= scenario::kMaxSweepSpread))
        db.fail("meta: spread: " + shown(value) + " is not a number from 0 to " +
                sim::formatNumber(scenario::kMaxSweepSpread));
    } else if (key == "seed") {
      if (!strictInteger(value, 0, scenario::kMaxSweepSeed, n))
        db.fail("meta: seed: " + shown(value) + " is not a whole number from 0 to " +
                std::to_string(scenario::kMaxSweepSeed));
    } else if (key == "distribution") {
      const auto& known = scenario::sweepDistributionNames();
      if (std::find(known.begin(), known.end(), value) == known.end())
        db.fail("meta: distribution: " + shown(value) + " is not one of uniform, normal");
    } else if (key == "parameters") {
      const auto& known = scenario::sweepParameterNames();
      for (const auto& p : names(db, "parameters", value, "_"))
        if (std::find(known.begin(), known.end(), p) == known.end())
          db.fail("meta: parameters: " + shown(p) + " is not one of mass, inertia, length");
    }
  }
}

// The meta table's rows in the file's order: each key a name, and there once.
SweepMeta readMetaRows(Reader& db) {
  SweepMeta meta;
  Statement s = db.prepare("SELECT key, value FROM meta ORDER BY rowid");
  if (sqlite3_column_count(s.get()) != 2) db.fail("meta: not the columns key, value");
  for (std::size_t row = 1; db.step(s.get()); ++row) {
    if (row > kMaxMetaRows) db.fail("meta: more than " + std::to_string(kMaxMetaRows) + " rows");
    const Cells c(db, s.get(), "meta: row " + std::to_string(row));
    std::string key = c.text(0);
    if (!nameLike(key, "_")) c.fail(0, shown(key) + " is not a key (letters, digits, _)");
    const Cells named(db, s.get(), "meta: row " + std::to_string(row) + " (" + key + ")");
    std::string value = named.text(1);
    for (const auto& [k, v] : meta)
      if (k == key) c.fail(0, shown(key) + " is there twice");
    meta.emplace_back(std::move(key), std::move(value));
  }
  return meta;
}

// The columns of `runs`, by name and in order: the leading ones, the draws and the metrics the
// meta table names, the trailing ones.
void checkRunColumns(const Reader& db, sqlite3_stmt* st, const SweepColumns& columns) {
  std::vector<std::string> expected = kLeading;
  expected.insert(expected.end(), columns.draws.begin(), columns.draws.end());
  expected.insert(expected.end(), columns.metrics.begin(), columns.metrics.end());
  expected.insert(expected.end(), kTrailing.begin(), kTrailing.end());
  const int n = sqlite3_column_count(st);
  if (n != static_cast<int>(expected.size()))
    db.fail("runs: " + std::to_string(n) + " columns, the meta table names " +
            std::to_string(expected.size()));
  for (int i = 0; i < n; ++i)
    if (sqlite3_column_name(st, i) != expected[i])
      db.fail("runs: column " + std::to_string(i + 1) + " is " + shown(sqlite3_column_name(st, i)) +
              ", expected \"" + expected[i] + "\"");
}

// What the meta table says the rows of `runs` may hold, and the runs read so far.
struct RunsRead {
  const SweepColumns& columns;
  const std::vector<std::string>& controllers;
  long runs;
  std::set<std::pair<std::size_t, long>> seen;  // (controller, run)
};

// Row `row` of `runs`, each cell checked; a (controller, run) pair read before is an error.
RunRow readRunRow(const Reader& db, sqlite3_stmt* st, std::size_t row, RunsRead& read) {
  Cells c(db, st, "runs: row " + std::to_string(row));
  RunRow r;
  int i = 0;
  const long long run = c.integer(i);
  if (run < 0 || run >= read.runs)
    c.fail(i, std::to_string(run) + " is not a run of 0 to " + std::to_string(read.runs - 1));
  r.run = static_cast<long>(run);
  ++i;
  r.controller = c.text(i);
  const auto which = std::find(read.controllers.begin(), read.controllers.end(), r.controller);
  if (which == read.controllers.end())
    c.fail(i, shown(r.controller) + " is not one of the meta's controllers");
  ++i;
  c = Cells(db, st,
            "runs: row " + std::to_string(row) + " (run " + std::to_string(run) + " of " +
                r.controller + ")");
  if (!read.seen.insert({static_cast<std::size_t>(which - read.controllers.begin()), r.run}).second)
    db.fail("runs: row " + std::to_string(row) + ": run " + std::to_string(run) + " of " +
            r.controller + " is there twice");
  const std::string seed = c.text(i);
  if (seed.size() != 16 || seed.find_first_not_of("0123456789abcdef") != std::string::npos)
    c.fail(i, shown(seed) + " is not 16 hexadecimal digits");
  r.seed = std::strtoull(seed.c_str(), nullptr, 16);
  ++i;
  for (std::size_t k = 0; k < read.columns.draws.size(); ++k) r.draws.push_back(c.finite(i++));
  for (std::size_t k = 0; k < read.columns.metrics.size(); ++k) r.metrics.push_back(c.number(i++));
  const std::string status = c.text(i);
  if (status != "ok" && status != "failed") c.fail(i, shown(status) + " is not ok or failed");
  r.ok = status == "ok";
  ++i;
  r.reason = c.text(i++);
  const long long steps = c.integer(i);
  if (steps < 0) c.fail(i, std::to_string(steps) + ", expected a count >= 0");
  r.steps = static_cast<long>(steps);
  ++i;
  r.wall_s = c.finite(i);
  if (r.wall_s < 0) c.fail(i, sim::formatNumber(r.wall_s) + ", expected a time >= 0");
  return r;
}

}  // namespace

SweepData readSweepDatabase(const std::filesystem::path& path) {
  Reader db(path);
  db.requireTable("meta");
  db.requireTable("runs");
  SweepData data;
  data.meta = readMetaRows(db);
  std::vector<std::string> controllers;
  long runs = 0;
  checkMeta(db, data.meta, data.columns, controllers, runs);
  data.meta.erase(std::remove_if(data.meta.begin(), data.meta.end(),
                                 [](const auto& e) {
                                   return e.first == "draw_columns" || e.first == "metric_columns";
                                 }),
                  data.meta.end());
  // No ORDER BY: rows are checked as they come (a bound on them holds before any sort), and
  // sorted here.
  Statement s = db.prepare("SELECT * FROM runs");
  checkRunColumns(db, s.get(), data.columns);
  RunsRead read{data.columns, controllers, runs, {}};
  for (std::size_t row = 1; db.step(s.get()); ++row)
    data.rows.push_back(readRunRow(db, s.get(), row, read));
  sortRows(data);
  return data;
}

}  // namespace spacearm::sweep
