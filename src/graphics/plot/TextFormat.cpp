// Exact decimal writing, minus signs, sub/superscripts, unit labels and UTF-8 repair.
#include "graphics/plot/TextFormat.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace spacearm::graphics::plot {

std::string formatDecimal(std::int64_t mantissa, int exp10) {
  const bool negative = mantissa < 0;
  // Digits of |mantissa| (safe for INT64_MIN through unsigned arithmetic).
  const std::uint64_t mag =
      negative ? static_cast<std::uint64_t>(0) - static_cast<std::uint64_t>(mantissa)
               : static_cast<std::uint64_t>(mantissa);
  std::string digits = std::to_string(mag);
  std::string body;
  if (exp10 >= 0) {
    body = digits + (mag == 0 ? std::string() : std::string(static_cast<std::size_t>(exp10), '0'));
  } else {
    const auto decimals = static_cast<std::size_t>(-exp10);
    if (digits.size() <= decimals) digits.insert(0, decimals + 1 - digits.size(), '0');
    body =
        digits.substr(0, digits.size() - decimals) + "." + digits.substr(digits.size() - decimals);
  }
  return (negative && mag != 0) ? std::string(kMinus) + body : body;
}

std::string formatNumber(double v, int decimals) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v < 0 ? std::string(kMinus) + "\u221E" : "\u221E";
  if (decimals < 0) decimals = 0;
  if (decimals > 17) decimals = 17;
  // The shortest round-trip form of v is its intended decimal value: round that, not the
  // binary value, so that formatNumber(0.125, 2) = "0.13" and 0.1 + 0.2 gives "0.30".
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (res.ec != std::errc()) throw std::runtime_error("formatNumber: to_chars failed");
  std::string sci(buf, res.ptr);
  const bool negative = sci[0] == '-';
  if (negative) sci.erase(0, 1);
  const auto epos = sci.find('e');
  const int e = std::stoi(sci.substr(epos + 1));
  std::string digits;
  for (char c : sci.substr(0, epos))
    if (c != '.') digits.push_back(c);
  // value = 0.d1d2d3... * 10^(e+1); keep the digits before position (e + 1 + decimals).
  const int keep = e + 1 + decimals;
  std::string kept;
  bool round_up = false;
  if (keep <= 0) {
    kept = "0";
    round_up = keep == 0 && digits[0] >= '5';
    if (round_up) kept = "1";
  } else {
    kept = digits.substr(0, std::min<std::size_t>(digits.size(), static_cast<std::size_t>(keep)));
    if (static_cast<int>(kept.size()) < keep) kept.append(keep - kept.size(), '0');
    round_up = static_cast<std::size_t>(keep) < digits.size() && digits[keep] >= '5';
    if (round_up) {
      int i = static_cast<int>(kept.size()) - 1;
      while (i >= 0 && kept[i] == '9') kept[i--] = '0';
      if (i < 0)
        kept.insert(0, "1");
      else
        ++kept[i];
    }
  }
  // kept is an integer = round(|v| * 10^decimals).
  std::string body;
  const auto dec = static_cast<std::size_t>(decimals);
  if (kept.size() <= dec) kept.insert(0, dec + 1 - kept.size(), '0');
  body = kept.substr(0, kept.size() - dec);
  if (dec > 0) body += "." + kept.substr(kept.size() - dec);
  // Strip redundant leading zeros of the integer part.
  while (body.size() > 1 && body[0] == '0' && body[1] != '.') body.erase(0, 1);
  const bool zero = body.find_first_not_of("0.") == std::string::npos;
  return (negative && !zero) ? std::string(kMinus) + body : body;
}

std::string withUnicodeMinus(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 8);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool starts = i == 0 || s[i - 1] == ' ' || s[i - 1] == '(' || s[i - 1] == '[' ||
                        s[i - 1] == 'e' || s[i - 1] == 'E';
    const bool before_number =
        i + 1 < s.size() && ((s[i + 1] >= '0' && s[i + 1] <= '9') || s[i + 1] == '.');
    if (c == '-' && starts && before_number)
      out += kMinus;
    else
      out.push_back(c);
  }
  return out;
}

namespace {
std::string scriptDigits(int n, const char* const* digits, std::string_view minus) {
  std::string out;
  long long v = n;
  if (v < 0) {
    out += minus;
    v = -v;
  }
  const std::string d = std::to_string(v);
  for (char c : d) out += digits[c - '0'];
  return out;
}
}  // namespace

std::string superscript(int n) {
  static const char* const digits[] = {"\u2070", "\u00B9", "\u00B2", "\u00B3", "\u2074",
                                       "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  return scriptDigits(n, digits, "\u207B");
}

std::string subscript(int n) {
  static const char* const digits[] = {"\u2080", "\u2081", "\u2082", "\u2083", "\u2084",
                                       "\u2085", "\u2086", "\u2087", "\u2088", "\u2089"};
  return scriptDigits(n, digits, "\u208B");
}

std::string axisLabel(std::string_view name, std::string_view symbol, std::string_view unit) {
  std::string out(name);
  if (!symbol.empty()) {
    if (!out.empty()) out += ' ';
    out += symbol;
  }
  if (!unit.empty() && unit != "1") {
    if (!out.empty()) out += ' ';
    out += '(';
    out += unit;
    out += ')';
  }
  return out;
}

SiPrefix siPrefixFor(double largest, int fallback_exp10) {
  // Index i stands for 10^(-3 i); the factors are exact decimal powers, not products of 1000.
  static constexpr std::string_view kPrefixes[] = {"", "m", "\u00B5", "n", "p", "f", "a"};
  static constexpr double kFactors[] = {1, 1e3, 1e6, 1e9, 1e12, 1e15, 1e18};
  constexpr int kLast = 6;
  int i = std::clamp(-fallback_exp10 / 3, 0, kLast);
  const double m = std::abs(largest);
  if (m > 0 && std::isfinite(m)) {
    i = 0;
    // The value as it would be written (m * factor), not a logarithm: 1e-6 is 1 µ, not 1000 n.
    while (i < kLast && m * kFactors[i] < 1) ++i;
  }
  return {kFactors[i], kPrefixes[i]};
}

}  // namespace spacearm::graphics::plot
