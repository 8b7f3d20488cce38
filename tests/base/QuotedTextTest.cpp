// Quoting: a shell reads back the very text, the terminal sees no control character, and a
// spreadsheet sees no formula.
#include "base/QuotedText.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

using spacearm::base::shellQuoted;
using spacearm::base::spreadsheetSafe;
using spacearm::base::terminalSafe;

// What /bin/sh makes of `printf %s WORD`: the word as the shell parsed it.
std::string throughTheShell(const std::string& word) {
  FILE* p = popen(("printf %s " + word).c_str(), "r");
  std::string out;
  std::array<char, 256> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

TEST(QuotedText, AShellReadsBackTheVeryText) {
  for (const std::string text :
       {"0.2", "runs/a b", "$(touch /tmp/spacearm-pwned)", "`id`", "it's", "a;b|c&d", "*", "~root",
        "x\ny", "'", "''", "\\", "!event", "--force", "=1", "#c", "a\"b"}) {
    EXPECT_EQ(throughTheShell(shellQuoted(text)), text) << text;
  }
  EXPECT_EQ(shellQuoted("case-1.toml"), "case-1.toml");
  EXPECT_EQ(shellQuoted(""), "''");
  EXPECT_EQ(shellQuoted("$(x)"), "'$(x)'");
}

TEST(QuotedText, EchoedTextHoldsNoControlCharacter) {
  EXPECT_EQ(terminalSafe("name\x1b]0;owned\x07"), "name\\e]0;owned\\x07");
  EXPECT_EQ(terminalSafe("a\nb\tc\rd\x7f"), "a\\nb\\tc\\rd\\x7f");
  EXPECT_EQ(terminalSafe("\xc2\x9b"
                         "31m"),
            "\\u009b31m");  // C1 CSI
  EXPECT_EQ(terminalSafe("\xce\xb8 = 1.5 rad \xc2\xb0"), "\xce\xb8 = 1.5 rad \xc2\xb0");
  for (int c = 0; c < 0x20; ++c) {
    const std::string s = terminalSafe(std::string(1, static_cast<char>(c)));
    for (char k : s) EXPECT_GE(static_cast<unsigned char>(k), 0x20) << c;
  }
}

TEST(QuotedText, MessagesKeepTheirLinesAndLoseTheirControls) {
  EXPECT_EQ(spacearm::base::terminalSafeLines("one\x1b[2J\ntwo\r\n"), "one\\e[2J\ntwo\\r\n");
  EXPECT_EQ(spacearm::base::terminalSafeLines(""), "");
  EXPECT_EQ(spacearm::base::terminalSafeLines("\n\n"), "\n\n");
}

TEST(QuotedText, SpreadsheetCellsCarryNoFormula) {
  EXPECT_EQ(spreadsheetSafe("=HYPERLINK(\"x\")"), "'=HYPERLINK(\"x\")");
  EXPECT_EQ(spreadsheetSafe("+cmd"), "'+cmd");
  EXPECT_EQ(spreadsheetSafe("-2+3"), "'-2+3");
  EXPECT_EQ(spreadsheetSafe("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(spreadsheetSafe("\tx"), "'\tx");
  EXPECT_EQ(spreadsheetSafe("-1.5e-3"), "-1.5e-3");
  EXPECT_EQ(spreadsheetSafe("+2"), "+2");
  EXPECT_EQ(spreadsheetSafe("diverged"), "diverged");
  EXPECT_EQ(spreadsheetSafe(""), "");
}

}  // namespace
