// A run's record: named columns sampled at the output instants, and its CSV form.
#pragma once

#include <string>
#include <vector>

namespace spacearm::sim {

class Trace {
 public:
  Trace() = default;
  explicit Trace(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rowCount() const { return columns_.empty() ? 0 : data_.front().size(); }
  int indexOf(const std::string& column) const;  // -1 when absent

  void appendRow(const std::vector<double>& row);
  // Gives back the room the columns grew into beyond their rows (up to half of it): a report
  // holds every run's record at once.
  void shrinkToFit();
  // The same columns with the last row alone (none when there is no row): what a finished
  // report case keeps of a run once its files are written.
  Trace lastRow() const;
  // One column over time. Throws std::out_of_range naming the column when absent.
  const std::vector<double>& column(const std::string& name) const;

  // Header line, then one row per instant; numbers in the shortest form that reads back exactly.
  std::string toCsv() const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> data_;  // column-major
};

// The shortest decimal text that reads back as exactly x ("nan", "inf", "-inf" otherwise).
std::string formatNumber(double x);

// The digits after the decimal point of formatNumber(x) (0.02 -> 2, 1e-05 -> 5, 3 -> 0).
int decimalsOf(double x);

// Point k of the grid origin + k step, as the decimal it stands for: origin + k step rounded to
// the decimals of origin and step (0.7 rather than 35 * 0.02 = 0.7000000000000001), so that
// grids written by different runs join on their values. The plain origin + k step when those
// decimals are too many for the rounding to be exact.
double gridPoint(double origin, double step, long k);

}  // namespace spacearm::sim
