// The SQLite file of a sweep: one transaction and prepared statements to write it, checked
// column by column when it is read back.
#include "sweep/SweepDatabase.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace spacearm::sweep {

namespace {

// The first and last columns of the runs table; the drawn parameters and the metrics between.
const std::vector<std::string> kLeading = {"run", "controller", "seed"};
const std::vector<std::string> kTrailing = {"status", "reason", "steps", "wall_s"};

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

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
  rows.emplace_back("draw_columns", joined(data.columns.draws));
  rows.emplace_back("metric_columns", joined(data.columns.metrics));
  for (const auto& [k, v] : rows) {
    db.bind(meta.get(), 1, k);
    db.bind(meta.get(), 2, v);
    db.step(meta.get());
  }

  const std::size_t n =
      kLeading.size() + data.columns.draws.size() + data.columns.metrics.size() + kTrailing.size();
  std::string insert = "INSERT INTO runs VALUES (";
  for (std::size_t i = 1; i <= n; ++i) insert += (i > 1 ? ", ?" : "?") + std::to_string(i);
  Statement run = db.prepare(insert + ")");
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

SweepData readSweepDatabase(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw SweepError(path.string() + ": no such file");
  Connection db(path, SQLITE_OPEN_READONLY);
  SweepData data;
  {
    Statement s = db.prepare("SELECT key, value FROM meta ORDER BY rowid");
    while (sqlite3_step(s.get()) == SQLITE_ROW)
      data.meta.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 0)),
                             reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 1)));
  }
  const std::string where = path.string();
  const std::string version = metaValue(data.meta, "schema_version", where);
  if (version != std::to_string(kSweepSchemaVersion))
    db.fail("meta: schema_version " + version + ", this spacearm reads " +
            std::to_string(kSweepSchemaVersion));
  data.columns.draws = split(metaValue(data.meta, "draw_columns", where));
  data.columns.metrics = split(metaValue(data.meta, "metric_columns", where));
  data.meta.erase(std::remove_if(data.meta.begin(), data.meta.end(),
                                 [](const auto& e) {
                                   return e.first == "draw_columns" || e.first == "metric_columns";
                                 }),
                  data.meta.end());

  std::vector<std::string> expected = kLeading;
  expected.insert(expected.end(), data.columns.draws.begin(), data.columns.draws.end());
  expected.insert(expected.end(), data.columns.metrics.begin(), data.columns.metrics.end());
  expected.insert(expected.end(), kTrailing.begin(), kTrailing.end());
  Statement s = db.prepare("SELECT * FROM runs ORDER BY controller, run");
  const int n = sqlite3_column_count(s.get());
  if (n != static_cast<int>(expected.size()))
    db.fail("runs: " + std::to_string(n) + " columns, the meta table names " +
            std::to_string(expected.size()));
  for (int i = 0; i < n; ++i)
    if (sqlite3_column_name(s.get(), i) != expected[i])
      db.fail("runs: column " + std::to_string(i + 1) + " is \"" + sqlite3_column_name(s.get(), i) +
              "\", expected \"" + expected[i] + "\"");
  auto text = [&](int i) {
    const unsigned char* t = sqlite3_column_text(s.get(), i);
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
  };
  auto number = [&](int i) -> std::optional<double> {
    if (sqlite3_column_type(s.get(), i) == SQLITE_NULL) return std::nullopt;
    return sqlite3_column_double(s.get(), i);
  };
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
    RunRow r;
    int i = 0;
    r.run = static_cast<long>(sqlite3_column_int64(s.get(), i++));
    r.controller = text(i++);
    r.seed = std::strtoull(text(i++).c_str(), nullptr, 16);
    for (std::size_t k = 0; k < data.columns.draws.size(); ++k)
      r.draws.push_back(number(i++).value_or(NAN));
    for (std::size_t k = 0; k < data.columns.metrics.size(); ++k) r.metrics.push_back(number(i++));
    r.ok = text(i++) == "ok";
    r.reason = text(i++);
    r.steps = static_cast<long>(sqlite3_column_int64(s.get(), i++));
    r.wall_s = number(i++).value_or(0);
    data.rows.push_back(std::move(r));
  }
  if (rc != SQLITE_DONE) db.fail("runs: cannot be read");
  sortRows(data);
  return data;
}

}  // namespace spacearm::sweep
