// Reading a trace.csv (as written by sim::Trace::toCsv) back into a sim::Trace, and writing one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sim/Trace.h"

namespace spacearm::report {

// Parses CSV text: a header line of unique, non-empty column names, then one row of numbers per
// line, as many as there are columns. A number is anything std::from_chars reads as a double in
// full (so "nan", "inf", "-inf" and the shortest round-trip forms of Trace::toCsv), with spaces
// around it allowed. A "\r" before a line end is ignored, as are empty lines at the end; an empty
// line between rows is an error. Values read back exactly: parseTraceCsv(x.toCsv()).toCsv() ==
// x.toCsv(). Throws std::runtime_error "<source>:<line>: <what>" (source: a file name or a
// caller's label) on malformed input.
sim::Trace parseTraceCsv(std::string_view text, const std::string& source = "<trace>");

// Reads the file and parses it (errors name the file). Throws std::runtime_error when the file
// cannot be read.
sim::Trace readTraceCsv(const std::filesystem::path& path);

// Writes trace.toCsv() to path atomically (a temporary file and a rename).
void writeTraceCsv(const std::filesystem::path& path, const sim::Trace& trace);

}  // namespace spacearm::report
