// Options several subcommands share, with one meaning and one check each.
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

namespace spacearm::cli {

// s of wall time a single run may take before it is stopped and reported as failed; no paper
// case comes near it (the longest takes ~1 s).
constexpr double kDefaultMaxWall = 600;

// --out DIR and --force.
void addOutputOptions(CLI::App& cmd, std::string& out, bool& force, const std::string& default_out);
// --jobs N: 1 to 256 simulations at once (0, the default: the number of cores).
void addJobsOption(CLI::App& cmd, int& jobs);
// --max-wall SECONDS.
void addMaxWallOption(CLI::App& cmd, double& max_wall);
// --quiet: no progress, info or warning lines; errors only (and the command's own output: the
// TOML of `show`, the JSON of `dem`, ...).
void addQuietOption(CLI::App& cmd);
bool quiet();
// Where progress and info lines go: stderr, or nowhere under --quiet.
std::ostream& info();

// Every numeric option of `app` and its subcommands (CLI11's type FLOAT, INT or UINT, one value
// or several) refuses NaN, infinities and what does not read as a number whole, naming the
// option; an option's own range check comes on top. Called once, after every option is added.
void checkEveryNumber(CLI::App& app);

// One scenario: a file (positional), or an embedded case by name (--case NAME).
void addScenarioOptions(CLI::App& cmd, std::string& file, std::string& embedded_case);

}  // namespace spacearm::cli
