// Trace CSV reading: strict parsing with file:line errors, exact number round trips.
#include "report/TraceCsv.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unordered_set>
#include <vector>

#include "report/plot/Output.h"

namespace spacearm::report {
namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

std::string_view trimSpaces(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The fields of one line, split at every comma.
std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

// Shows a field in an error message: quoted, shortened when long.
std::string quoted(std::string_view field) {
  constexpr std::size_t kMax = 40;
  if (field.size() > kMax) return "'" + std::string(field.substr(0, kMax)) + "...'";
  return "'" + std::string(field) + "'";
}

}  // namespace

sim::Trace parseTraceCsv(std::string_view text, const std::string& source) {
  // Lines, each without its "\n" and a "\r" before it; empty lines at the end dropped.
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  while (!lines.empty() && trimSpaces(lines.back()).empty()) lines.pop_back();
  if (lines.empty()) fail(source, 1, "empty file: no header line");

  std::vector<std::string> columns;
  std::unordered_set<std::string> seen;
  for (std::string_view f : splitFields(lines[0])) {
    const std::string name(trimSpaces(f));
    if (name.empty())
      fail(source, 1, "empty column name (column " + std::to_string(columns.size() + 1) + ")");
    if (!seen.insert(name).second) fail(source, 1, "column '" + name + "' appears twice");
    columns.push_back(name);
  }

  sim::Trace trace(columns);
  std::vector<double> row(columns.size());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line_no = i + 1;
    if (trimSpaces(lines[i]).empty()) fail(source, line_no, "empty line between rows");
    const auto fields = splitFields(lines[i]);
    if (fields.size() != columns.size())
      fail(source, line_no,
           std::to_string(fields.size()) + " values for " + std::to_string(columns.size()) +
               " columns");
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string_view f = trimSpaces(fields[c]);
      double v = 0.0;
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || r.ec == std::errc::invalid_argument || r.ptr != f.data() + f.size())
        fail(source, line_no, "column '" + columns[c] + "': not a number: " + quoted(f));
      if (r.ec == std::errc::result_out_of_range)
        fail(source, line_no,
             "column '" + columns[c] + "': out of the range of double: " + quoted(f));
      row[c] = v;
    }
    trace.appendRow(row);
  }
  return trace;
}

sim::Trace readTraceCsv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return parseTraceCsv(text.str(), path.string());
}

void writeTraceCsv(const std::filesystem::path& path, const sim::Trace& trace) {
  plot::writeFileAtomic(path, trace.toCsv());
}

}  // namespace spacearm::report
