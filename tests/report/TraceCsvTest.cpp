// TraceCsv: exact round trips through Trace::toCsv, and errors that name the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "report/TraceCsv.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The message of the std::runtime_error that f throws ("" if none).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TraceCsv, RoundTripIsExact) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> special = {0.1,
                                       -0.1,
                                       1.0 / 3.0,
                                       3.141592653589793,
                                       1e-300,
                                       std::numeric_limits<double>::denorm_min(),
                                       -std::numeric_limits<double>::denorm_min(),
                                       std::numeric_limits<double>::max(),
                                       std::numeric_limits<double>::lowest(),
                                       std::numeric_limits<double>::min(),
                                       123456789012345678.0,
                                       2.5e-7,
                                       inf,
                                       -inf,
                                       std::numeric_limits<double>::quiet_NaN(),
                                       0.0,
                                       1.0,
                                       -42.0};
  sim::Trace trace({"t", "q2", "q3", "S2"});
  for (std::size_t i = 0; i < special.size(); ++i)
    trace.appendRow({0.01 * static_cast<double>(i), special[i], special[(i + 5) % special.size()],
                     -special[(i + 11) % special.size()]});
  std::mt19937_64 rng(20140101);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 2000; ++i) {
    std::vector<double> row(4);
    for (auto& v : row) {
      const std::uint64_t b = bits(rng);
      std::memcpy(&v, &b, sizeof v);  // any double, NaN payloads included
    }
    trace.appendRow(row);
  }

  const std::string csv = trace.toCsv();
  const sim::Trace back = parseTraceCsv(csv, "mem");
  EXPECT_EQ(back.columns(), trace.columns());
  ASSERT_EQ(back.rowCount(), trace.rowCount());
  EXPECT_EQ(back.toCsv(), csv);
  for (const auto& c : trace.columns()) {
    const auto& a = trace.column(c);
    const auto& b = back.column(c);
    for (std::size_t r = 0; r < a.size(); ++r) {
      if (std::isnan(a[r])) {
        EXPECT_TRUE(std::isnan(b[r])) << c << " row " << r;
      } else if (a[r] == 0.0) {
        EXPECT_EQ(b[r], 0.0) << c << " row " << r;  // toCsv writes -0 as "0"
      } else {
        EXPECT_TRUE(sameBits(a[r], b[r])) << c << " row " << r << ": " << a[r] << " vs " << b[r];
      }
    }
  }
}

TEST(TraceCsv, ReadsFilesAndAcceptsCrlfAndTrailingBlankLines) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tracecsv";
  fs::create_directories(dir);
  sim::Trace trace({"t", "q2"});
  trace.appendRow({0.0, 0.5});
  trace.appendRow({0.1, -std::numeric_limits<double>::infinity()});
  writeTraceCsv(dir / "trace.csv", trace);
  EXPECT_EQ(readTraceCsv(dir / "trace.csv").toCsv(), trace.toCsv());

  const sim::Trace crlf = parseTraceCsv("t, q2\r\n0, 0.5\r\n0.1,-inf\r\n\r\n\n", "crlf");
  EXPECT_EQ(crlf.toCsv(), trace.toCsv());
  const sim::Trace no_newline = parseTraceCsv("t,q2\n0,0.5\n0.1,-inf", "x");
  EXPECT_EQ(no_newline.toCsv(), trace.toCsv());
  const sim::Trace header_only = parseTraceCsv("t,q2\n", "x");
  EXPECT_EQ(header_only.rowCount(), 0u);
  EXPECT_EQ(header_only.columns(), (std::vector<std::string>{"t", "q2"}));
}

TEST(TraceCsv, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,1\n0.1,abc\n", "run/trace.csv"); }),
            "run/trace.csv:3: column 'q2': not a number: 'abc'");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,1\n0.1\n", "f.csv"); }),
            "f.csv:3: 1 values for 2 columns");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,1,2\n", "f.csv"); }),
            "f.csv:2: 3 values for 2 columns");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,1\n\n0.2,3\n", "f.csv"); }),
            "f.csv:3: empty line between rows");
  EXPECT_EQ(errorOf([] { parseTraceCsv("", "f.csv"); }), "f.csv:1: empty file: no header line");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2,t\n", "f.csv"); }),
            "f.csv:1: column 't' appears twice");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,,q2\n", "f.csv"); }),
            "f.csv:1: empty column name (column 2)");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,1e999\n", "f.csv"); }),
            "f.csv:2: column 'q2': out of the range of double: '1e999'");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,\n", "f.csv"); }),
            "f.csv:2: column 'q2': not a number: ''");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,1.5x\n", "f.csv"); }),
            "f.csv:2: column 'q2': not a number: '1.5x'");
  EXPECT_EQ(errorOf([] { parseTraceCsv("t,q2\n0,+1\n", "f.csv"); }),
            "f.csv:2: column 'q2': not a number: '+1'");

  const fs::path missing = fs::path(::testing::TempDir()) / "no-such-dir" / "trace.csv";
  const std::string e = errorOf([&] { readTraceCsv(missing); });
  EXPECT_NE(e.find(missing.string()), std::string::npos) << e;

  // A bad row in a file: the message starts with the file's path and the line number.
  const fs::path dir = fs::path(::testing::TempDir()) / "tracecsv-bad";
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "trace.csv", std::ios::binary);
    out << "t,q2\n0,0\n0.1,0.2\n0.2,nan\n0.3,oops\n";
  }
  EXPECT_EQ(errorOf([&] { readTraceCsv(dir / "trace.csv"); }),
            (dir / "trace.csv").string() + ":5: column 'q2': not a number: 'oops'");
}

}  // namespace
}  // namespace spacearm::report
