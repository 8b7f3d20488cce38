// The run cache's payload: a controller run written field by field, and read back with every
// count bounded by the bytes that are left.
#include "report/cache/RunRecord.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace spacearm::report {

namespace {

class Writer {
 public:
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void f64(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    u64(bits);
  }
  void text(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  void optF64(const std::optional<double>& x) {
    u8(x ? 1 : 0);
    if (x) f64(*x);
  }
  void optBool(const std::optional<bool>& x) { u8(x ? (*x ? 2 : 1) : 0); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads what Writer wrote; the first thing out of place makes it bad, and every read after that
// gives zeros.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  bool good() const { return good_; }
  bool atEnd() const { return good_ && pos_ == in_.size(); }
  std::size_t left() const { return in_.size() - pos_; }
  void fail() { good_ = false; }
  std::uint64_t u64() {
    if (!take(8)) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v |= std::uint64_t{static_cast<unsigned char>(in_[pos_ - 8 + i])} << (8 * i);
    return v;
  }
  std::uint8_t u8() { return take(1) ? static_cast<std::uint8_t>(in_[pos_ - 1]) : 0; }
  double f64() {
    const std::uint64_t bits = u64();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
  // A count of items of at least `item_bytes` each: never more than the bytes left can hold.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = u64();
    if (item_bytes > 0 && n > left() / item_bytes) fail();
    return good_ ? static_cast<std::size_t>(n) : 0;
  }
  std::string text() {
    const std::size_t n = count(1);
    if (!take(n)) return {};
    return std::string(in_.substr(pos_ - n, n));
  }
  std::optional<double> optF64() {
    const std::uint8_t flag = u8();
    if (flag > 1) fail();
    if (flag == 1) return f64();
    return std::nullopt;
  }
  std::optional<bool> optBool() {
    const std::uint8_t flag = u8();
    if (flag > 2) fail();
    if (flag == 0) return std::nullopt;
    return flag == 2;
  }
  bool flag() {
    const std::uint8_t b = u8();
    if (b > 1) fail();
    return b == 1;
  }

 private:
  bool take(std::size_t n) {
    if (!good_ || n > left()) {
      good_ = false;
      return false;
    }
    pos_ += n;
    return true;
  }
  std::string_view in_;
  std::size_t pos_ = 0;
  bool good_ = true;
};

void putTrace(Writer& w, const sim::Trace& t) {
  w.u64(t.columns().size());
  for (const auto& c : t.columns()) w.text(c);
  w.u64(t.rowCount());
  for (const auto& c : t.columns())
    for (double x : t.column(c)) w.f64(x);
}

sim::Trace getTrace(Reader& r) {
  std::vector<std::string> columns(r.count(8));
  for (auto& c : columns) c = r.text();
  const std::size_t rows = r.count(0);
  if (!r.good() || (!columns.empty() && rows > r.left() / 8 / columns.size())) {
    r.fail();
    return {};
  }
  std::vector<std::vector<double>> data(columns.size(), std::vector<double>(rows));
  for (auto& column : data)
    for (double& x : column) x = r.f64();
  if (!r.good()) return {};
  sim::Trace t(columns);
  std::vector<double> row(columns.size());
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < columns.size(); ++k) row[k] = data[k][i];
    t.appendRow(row);
  }
  return t;
}

void putJoint(Writer& w, const sim::JointMetrics& j) {
  for (double x : {j.iae, j.ise, j.itae, j.peak_torque}) w.f64(x);
  for (const auto* o : {&j.overshoot_pct, &j.settling_time_s, &j.steady_state_error_tail,
                        &j.tracking_error_max, &j.tracking_error_rms, &j.saturated_share,
                        &j.lower_excess, &j.upper_excess, &j.velocity_excess})
    w.optF64(*o);
}

sim::JointMetrics getJoint(Reader& r) {
  sim::JointMetrics j;
  for (double* x : {&j.iae, &j.ise, &j.itae, &j.peak_torque}) *x = r.f64();
  for (auto* o : {&j.overshoot_pct, &j.settling_time_s, &j.steady_state_error_tail,
                  &j.tracking_error_max, &j.tracking_error_rms, &j.saturated_share, &j.lower_excess,
                  &j.upper_excess, &j.velocity_excess})
    *o = r.optF64();
  return j;
}

void putMetrics(Writer& w, const sim::RunMetrics& m) {
  w.u64(m.joints.size());
  for (const auto& j : m.joints) putJoint(w, j);
  for (double x : {m.effort, m.chattering, m.base_rotation_max, m.base_rotation_final,
                   m.time_outside_boundary_s, m.rise_threshold_V, m.rise_threshold_VM})
    w.f64(x);
  for (const auto* o :
       {&m.disturbance_peak, &m.recovery_time_s, &m.dV_rising_share, &m.dVM_rising_share})
    w.optF64(*o);
  w.u8(m.has_limits ? 1 : 0);
  w.u8(m.has_motions ? 1 : 0);
  w.u8(m.task ? 1 : 0);
  if (!m.task) return;
  const sim::TaskMetrics& t = *m.task;
  for (double x : {t.ee_error_final, t.ee_error_max, t.ee_error_rms, t.base_rate_max}) w.f64(x);
  for (const auto* o : {&t.ee_rotation_error_final, &t.ee_rotation_error_max}) w.optF64(*o);
  w.f64(t.sigma_min);
  w.optF64(t.singular_time_s);
}

sim::RunMetrics getMetrics(Reader& r) {
  sim::RunMetrics m;
  // A joint's metrics take at least 4 doubles and 9 flags.
  m.joints.resize(r.count(4 * 8 + 9));
  for (auto& j : m.joints) j = getJoint(r);
  for (double* x : {&m.effort, &m.chattering, &m.base_rotation_max, &m.base_rotation_final,
                    &m.time_outside_boundary_s, &m.rise_threshold_V, &m.rise_threshold_VM})
    *x = r.f64();
  for (auto* o : {&m.disturbance_peak, &m.recovery_time_s, &m.dV_rising_share, &m.dVM_rising_share})
    *o = r.optF64();
  m.has_limits = r.flag();
  m.has_motions = r.flag();
  if (!r.flag()) return m;
  sim::TaskMetrics& t = m.task.emplace();
  for (double* x : {&t.ee_error_final, &t.ee_error_max, &t.ee_error_rms, &t.base_rate_max})
    *x = r.f64();
  for (auto* o : {&t.ee_rotation_error_final, &t.ee_rotation_error_max}) *o = r.optF64();
  t.sigma_min = r.f64();
  t.singular_time_s = r.optF64();
  return m;
}

void putVerdict(Writer& w, const sim::RunVerdict& v) {
  w.u8(static_cast<std::uint8_t>(v.verdict));
  w.optF64(v.settling_time_s);
  w.u64(v.reasons.size());
  for (const auto& s : v.reasons) w.text(s);
  w.optBool(v.torque_saturated);
  w.optBool(v.limit_exceeded);
  w.optF64(v.singular_time_s);
  w.optF64(v.singular_sigma_min);
}

sim::RunVerdict getVerdict(Reader& r) {
  sim::RunVerdict v;
  const std::uint8_t verdict = r.u8();
  if (verdict > static_cast<std::uint8_t>(sim::Verdict::OpenLoop)) r.fail();
  v.verdict = static_cast<sim::Verdict>(verdict);
  v.settling_time_s = r.optF64();
  v.reasons.resize(r.count(8));
  for (auto& s : v.reasons) s = r.text();
  v.torque_saturated = r.optBool();
  v.limit_exceeded = r.optBool();
  v.singular_time_s = r.optF64();
  v.singular_sigma_min = r.optF64();
  return v;
}

}  // namespace

std::string encodeRun(const scenario::ControllerRun& run) {
  Writer w;
  w.text(control::nameOf(run.controller));
  putTrace(w, run.result.trace);
  putTrace(w, run.result.full_rate);
  w.u8(run.result.ok ? 1 : 0);
  w.text(run.result.failure);
  w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(run.result.steps)));
  w.u8(run.metrics ? 1 : 0);
  if (run.metrics) putMetrics(w, *run.metrics);
  putVerdict(w, run.verdict);
  return std::move(w.bytes());
}

std::string encodeSweepRow(const sweep::RunRow& row) {
  Writer w;
  w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(row.run)));
  w.text(row.controller);
  w.u64(row.seed);
  w.u64(row.draws.size());
  for (double x : row.draws) w.f64(x);
  w.u64(row.metrics.size());
  for (const auto& m : row.metrics) w.optF64(m);
  w.u8(row.ok ? 1 : 0);
  w.text(row.reason);
  w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(row.steps)));
  return std::move(w.bytes());
}

std::optional<sweep::RunRow> decodeSweepRow(std::string_view bytes) {
  Reader r(bytes);
  sweep::RunRow row;
  row.run = static_cast<long>(static_cast<std::int64_t>(r.u64()));
  row.controller = r.text();
  row.seed = r.u64();
  row.draws.resize(r.count(8));
  for (double& x : row.draws) x = r.f64();
  row.metrics.resize(r.count(1));
  for (auto& m : row.metrics) m = r.optF64();
  row.ok = r.flag();
  row.reason = r.text();
  row.steps = static_cast<long>(static_cast<std::int64_t>(r.u64()));
  if (!r.atEnd()) return std::nullopt;
  return row;
}

std::optional<scenario::ControllerRun> decodeRun(std::string_view bytes) {
  Reader r(bytes);
  scenario::ControllerRun run;
  const std::optional<control::ControllerKind> kind = control::controllerKindNamed(r.text());
  if (!kind) return std::nullopt;
  run.controller = *kind;
  run.result.trace = getTrace(r);
  run.result.full_rate = getTrace(r);
  run.result.ok = r.flag();
  run.result.failure = r.text();
  const auto steps = static_cast<std::int64_t>(r.u64());
  if (steps < 0 || steps > INT32_MAX) r.fail();
  run.result.steps = static_cast<int>(steps);
  if (r.flag()) run.metrics = getMetrics(r);
  run.verdict = getVerdict(r);
  if (!r.atEnd()) return std::nullopt;
  return run;
}

namespace {

void putDoubles(Writer& w, const std::vector<double>& v) {
  w.u64(v.size());
  for (double x : v) w.f64(x);
}

std::vector<double> getDoubles(Reader& r) {
  std::vector<double> v(r.count(8));
  for (double& x : v) x = r.f64();
  return v;
}

void putSearch(Writer& w, const tune::TuneResult& s) {
  w.u8(s.feasible ? 1 : 0);
  putDoubles(w, s.x);
  w.u8(s.best.ok ? 1 : 0);
  w.f64(s.best.objective);
  putDoubles(w, s.best.constraints);
  for (int n : {s.evaluations, s.global_evaluations, s.polish_evaluations, s.failed_evaluations})
    w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(n)));
  w.text(s.global_algorithm);
  w.text(s.polish_algorithm);
}

tune::TuneResult getSearch(Reader& r) {
  tune::TuneResult s;
  s.feasible = r.flag();
  s.x = getDoubles(r);
  s.best.ok = r.flag();
  s.best.objective = r.f64();
  s.best.constraints = getDoubles(r);
  for (int* n :
       {&s.evaluations, &s.global_evaluations, &s.polish_evaluations, &s.failed_evaluations}) {
    const auto v = static_cast<std::int64_t>(r.u64());
    if (v < 0 || v > INT32_MAX) r.fail();
    *n = static_cast<int>(v);
  }
  s.global_algorithm = r.text();
  s.polish_algorithm = r.text();
  return s;
}

}  // namespace

std::string encodeTuning(const study::CaseTuning& t) {
  Writer w;
  w.text(t.case_name);
  w.f64(t.judged_duration);
  w.u8(t.search ? 1 : 0);
  if (t.search) putSearch(w, *t.search);
  putDoubles(w, t.centre);
  w.u8(t.tuned_metrics ? 1 : 0);
  if (t.tuned_metrics) putMetrics(w, *t.tuned_metrics);
  w.text(t.failure);
  return std::move(w.bytes());
}

bool decodeTuning(std::string_view bytes, study::CaseTuning& t) {
  Reader r(bytes);
  study::CaseTuning read;
  read.case_name = r.text();
  read.judged_duration = r.f64();
  if (r.flag()) read.search = getSearch(r);
  read.centre = getDoubles(r);
  if (r.flag()) read.tuned_metrics = getMetrics(r);
  read.failure = r.text();
  if (!r.atEnd()) return false;
  t.case_name = std::move(read.case_name);
  t.judged_duration = read.judged_duration;
  t.search = std::move(read.search);
  t.centre = std::move(read.centre);
  t.tuned_metrics = std::move(read.tuned_metrics);
  t.failure = std::move(read.failure);
  return true;
}

}  // namespace spacearm::report
