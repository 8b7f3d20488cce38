// The spacearm subcommands, each registered on the CLI11 app by its own file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace spacearm::cli {

// Each returns the action to run when its subcommand was chosen; the action returns the exit
// status: 0 success, 1 a run that failed numerically, 2 bad input.
using Action = std::function<int()>;
Action addDemCommand(CLI::App& app);
Action addGjmCommand(CLI::App& app);
Action addRunCommand(CLI::App& app);
Action addFuzzyCommand(CLI::App& app);
Action addReportCommand(CLI::App& app);
Action addShowCommand(CLI::App& app);
Action addCompareCommand(CLI::App& app);
Action addFigureCommand(CLI::App& app);
Action addFrameCommand(CLI::App& app);
Action addListCommand(CLI::App& app);
Action addSweepCommand(CLI::App& app);
Action addMergeCommand(CLI::App& app);
Action addTuneCommand(CLI::App& app);

}  // namespace spacearm::cli
