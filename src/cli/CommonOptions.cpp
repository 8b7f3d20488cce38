// The shared options and their checks (a short message naming the option).
#include "cli/CommonOptions.h"

#include <cmath>
#include <iostream>
#include <optional>
#include <streambuf>

#include "base/JoinedText.h"
#include "base/QuotedText.h"
#include "scenario/EmbeddedScenarios.h"

namespace spacearm::cli {

namespace {

// The whole of `s` as a finite number, or nothing (NaN, infinities, trailing text, overflow).
std::optional<double> finiteNumber(const std::string& s) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(s, &used);
  } catch (...) {
    return std::nullopt;
  }
  if (used != s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

// A number in [lo, hi]; CLI11's own range check prints its bounds with every digit.
CLI::Validator between(double lo, double hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& s) -> std::string {
        const std::optional<double> x = finiteNumber(s);
        if (!x || *x < lo || *x > hi)
          return "must be " + what + " (got '" + base::terminalSafe(s) + "')";
        return "";
      },
      what);
}

// One process, one command line: the flag is the process's.
bool quiet_flag = false;

// A stream that drops what it is given.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
};

}  // namespace

void addQuietOption(CLI::App& cmd) {
  cmd.add_flag("--quiet,-q", quiet_flag, "Print errors only: no progress, info or warning lines");
}

bool quiet() {
  return quiet_flag;
}

std::ostream& info() {
  static NullBuffer null_buffer;
  static std::ostream null_stream(&null_buffer);
  return quiet_flag ? null_stream : std::cerr;
}

void addOutputOptions(CLI::App& cmd, std::string& out, bool& force,
                      const std::string& default_out) {
  cmd.add_option("--out", out, "Output folder (default: " + default_out + ")");
  cmd.add_flag("--force", force,
               "Write into a folder that holds files spacearm did not write (they are left alone)");
}

void addJobsOption(CLI::App& cmd, int& jobs) {
  cmd.add_option("--jobs", jobs, "Simulations in parallel, 1 to 256 (default: the number of cores)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != s.npos ||
                std::stoi(s) < 1 || std::stoi(s) > 256)
              return "must be a whole number from 1 to 256 (got '" + s + "')";
            return "";
          },
          "1-256"));
}

void addMaxWallOption(CLI::App& cmd, double& max_wall) {
  cmd.add_option("--max-wall", max_wall,
                 "Wall-time limit of each run in seconds, after which it is reported as failed "
                 "(default: 600)")
      ->check(between(0.001, 1e7, "a number of seconds from 0.001 to 1e7"));
}

void checkEveryNumber(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.rfind("FLOAT", 0) != 0 && type.rfind("INT", 0) != 0 && type.rfind("UINT", 0) != 0)
      continue;
    opt->check(CLI::Validator(
        [](std::string& s) -> std::string {
          if (!finiteNumber(s))
            return "must be a finite number (got '" + base::terminalSafe(s) + "')";
          return "";
        },
        "", "finite"));
  }
  for (CLI::App* sub : app.get_subcommands({})) checkEveryNumber(*sub);
}

void addScenarioOptions(CLI::App& cmd, std::string& file, std::string& embedded_case) {
  auto* positional = cmd.add_option("scenario", file, "Scenario file (TOML)");
  const std::string names =
      base::joined(scenario::embeddedScenarios(), ", ", [](const auto& e) { return e.name; });
  cmd.add_option("--case", embedded_case, "Embedded case: " + names)->excludes(positional);
}

}  // namespace spacearm::cli
