// Text of the user's put where it could do harm: into a shell command, onto a terminal, into a
// spreadsheet cell. One function for each place.
#pragma once

#include <string>
#include <string_view>

namespace spacearm::base {

// One shell word that stands for `text` whatever it holds: left bare when it is made only of
// characters no POSIX shell treats specially, else in single quotes ('\'' for a quote).
std::string shellQuoted(std::string_view text);

// `text` with every control character (C0, DEL, and the C1 range as UTF-8 code points) written
// as \n, \t, \r, \e or \xHH, so that a value echoed to the terminal cannot move the cursor,
// change colours or set the window title. Printable UTF-8 is left as it is.
std::string terminalSafe(std::string_view text);

// The same, line by line: the newlines of a multi-line message kept, everything else escaped.
std::string terminalSafeLines(std::string_view text);

// A CSV cell that a spreadsheet will not run as a formula: a text starting with '=', '+', '-',
// '@', a tab or a carriage return gets a leading "'" (OWASP's advice), except a number such
// as "-1.5e-3", which is left as it is. Quoting for CSV (commas, quotes) is the caller's.
std::string spreadsheetSafe(std::string_view cell);

}  // namespace spacearm::base
