// Text helpers for figures: exact decimals, the minus sign, sub/superscripts, labels with units.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace spacearm::graphics::plot {

// U+2212 MINUS SIGN, the typographic minus of numbers in figures.
inline constexpr std::string_view kMinus = "\u2212";

// mantissa * 10^exp10 written exactly, with max(0, -exp10) decimals: (25, -2) -> "0.25",
// (-3, 0) -> "−3", (7, 2) -> "700". Zero is "0" with the same decimals, never "−0".
std::string formatDecimal(std::int64_t mantissa, int exp10);

// v rounded to `decimals` places (half away from zero, on the decimal value of v's shortest
// round-trip form), with U+2212 for negatives and no "−0": formatNumber(0.1 + 0.2, 2) = "0.30".
std::string formatNumber(double v, int decimals);

// Replaces each ASCII hyphen-minus that starts a number (at the start or after a space or an
// opening bracket, followed by a digit or '.') with U+2212.
std::string withUnicodeMinus(std::string_view s);

// Unicode superscript / subscript digits of n, with ⁻ / ₋ for negatives: superscript(-3) = "⁻³".
std::string superscript(int n);
std::string subscript(int n);

// A quantity with its symbol and unit: axisLabel("time", "t", "s") = "time t (s)",
// axisLabel("torque", "τ" + subscript(2), "N m") = "torque τ₂ (N m)"; empty parts are left
// out, axisLabel("gain", "K_P", "") = "gain K_P". A unit of "1" or "" means dimensionless.
std::string axisLabel(std::string_view name, std::string_view symbol, std::string_view unit);

// The SI prefix that writes values whose largest magnitude is `largest` (in the unprefixed unit)
// with 1 to 999 before the point: a factor to multiply them by and the prefix, from atto (a,
// 10^-18) to the unit itself (factor 1, ""). siPrefixFor(7.4e-15) = {1e15, "f"}; below 10^-18,
// atto; 0 or not finite: `fallback_exp10` (a multiple of 3 in [-18, 0]).
struct SiPrefix {
  double factor = 1;
  std::string_view prefix;
};
SiPrefix siPrefixFor(double largest, int fallback_exp10 = 0);

}  // namespace spacearm::graphics::plot
