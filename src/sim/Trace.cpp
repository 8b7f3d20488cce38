// Trace storage and CSV output.
#include "sim/Trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "base/JoinedText.h"

namespace spacearm::sim {

Trace::Trace(std::vector<std::string> columns)
    : columns_(std::move(columns)), data_(columns_.size()) {}

int Trace::indexOf(const std::string& column) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == column) return static_cast<int>(i);
  return -1;
}

void Trace::appendRow(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::invalid_argument("Trace::appendRow: row has " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  for (std::size_t i = 0; i < row.size(); ++i) data_[i].push_back(row[i]);
}

void Trace::shrinkToFit() {
  for (auto& c : data_) c.shrink_to_fit();
}

Trace Trace::lastRow() const {
  Trace last(columns_);
  if (rowCount() == 0) return last;
  for (std::size_t c = 0; c < data_.size(); ++c) last.data_[c].push_back(data_[c].back());
  return last;
}

const std::vector<double>& Trace::column(const std::string& name) const {
  const int i = indexOf(name);
  if (i < 0) throw std::out_of_range("trace has no column '" + name + "'");
  return data_[i];
}

std::string formatNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return "0";  // also for -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

int decimalsOf(double x) {
  if (!std::isfinite(x)) return 0;
  const std::string s = formatNumber(std::abs(x));
  const auto e = s.find('e');
  const std::string mantissa = s.substr(0, e);
  const auto dot = mantissa.find('.');
  int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  if (e != std::string::npos) decimals -= std::stoi(s.substr(e + 1));
  return std::max(0, decimals);
}

double gridPoint(double origin, double step, long k) {
  const double raw = origin + static_cast<double>(k) * step;
  const int decimals = std::max(decimalsOf(origin), decimalsOf(step));
  if (decimals > 15 || !std::isfinite(raw)) return raw;
  // 10^d is exact for d <= 22, and n / 10^d is correctly rounded: the double nearest the decimal.
  double scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const double n = std::round(raw * scale);
  if (!(std::abs(n) < 9007199254740992.0)) return raw;  // 2^53: n would not be exact
  return n / scale;
}

std::string Trace::toCsv() const {
  std::string out = base::joined(columns_, ",") + "\n";
  for (std::size_t r = 0; r < rowCount(); ++r)
    out +=
        base::joined(data_, ",",
                     [r](const std::vector<double>& column) { return formatNumber(column[r]); }) +
        "\n";
  return out;
}

}  // namespace spacearm::sim
