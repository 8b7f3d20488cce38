// spacearm: the command line.
#include <malloc.h>

#include <iostream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "base/JoinedText.h"
#include "base/Provenance.h"
#include "base/QuotedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "scenario/ScenarioError.h"

namespace {

constexpr const char* kCommands[] = {"dem",   "gjm",     "run",    "fuzzy", "report",
                                     "show",  "compare", "figure", "frame", "list",
                                     "sweep", "merge",   "tune",   "help"};

std::string commandList() {
  return spacearm::base::joined(kCommands, ", ");
}

bool isCommand(const std::string& s) {
  for (const char* c : kCommands)
    if (s == c) return true;
  return false;
}

// Each command, added to `app` in the order of its help, with what it does ("help" is main's).
std::vector<std::pair<std::string, spacearm::cli::Action>> addCommands(CLI::App& app) {
  namespace cli = spacearm::cli;
  return {{"dem", cli::addDemCommand(app)},         {"gjm", cli::addGjmCommand(app)},
          {"run", cli::addRunCommand(app)},         {"fuzzy", cli::addFuzzyCommand(app)},
          {"report", cli::addReportCommand(app)},   {"show", cli::addShowCommand(app)},
          {"compare", cli::addCompareCommand(app)}, {"figure", cli::addFigureCommand(app)},
          {"frame", cli::addFrameCommand(app)},     {"list", cli::addListCommand(app)},
          {"sweep", cli::addSweepCommand(app)},     {"merge", cli::addMergeCommand(app)},
          {"tune", cli::addTuneCommand(app)}};
}

// What CLI11 would answer with "A subcommand is required": what is wrong, named instead. The
// exit code when the first word is refused, else nullopt.
std::optional<int> refusedFirstWord(CLI::App& app, int argc, char** argv) {
  if (argc < 2) {
    std::cerr << app.help() << "\nspacearm: a command is required (" << commandList() << ")\n";
    return 2;
  }
  const std::string first = argv[1];
  if (first != "--help" && first != "-h" && first != "--version" && !isCommand(first)) {
    std::cerr << "spacearm: unknown " << (first[0] == '-' ? "option" : "command") << " '" << first
              << "' (commands: " << commandList() << "; spacearm help COMMAND for its options)\n";
    return 2;
  }
  return std::nullopt;
}

// The exit code when parsing ends the program (help, version, a refused option), else nullopt.
std::optional<int> parseEnds(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 echoes the values it refuses: escaped, like every other message.
    std::ostringstream out, err;
    app.exit(e, out, err);
    std::cout << out.str();
    std::cerr << spacearm::base::terminalSafeLines(err.str());
    return 2;
  }
  return std::nullopt;
}

// `spacearm help [COMMAND]`.
int printHelp(CLI::App& app, const std::string& topic) {
  if (topic.empty()) {
    // app.help() would show the chosen subcommand's (help's own) help: the program's instead.
    std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
    return 0;
  }
  if (!isCommand(topic)) {
    std::cerr << "spacearm: help: unknown command '" << topic << "' (commands: " << commandList()
              << ")\n";
    return 2;
  }
  std::cout << app.get_subcommand(topic)->help();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Frames, figures and traces are buffers of a few MB, made and freed by the hundred: kept in
  // the heap instead of mmap'd and returned each time, they cost no page faults on reuse
  // (about a second of system time over the default report).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{
      "spacearm: free-floating space manipulator, its DEM, and the controllers of "
      "Kharabian (2014)"};
  app.set_version_flag("--version", spacearm::base::versionLine());
  app.require_subcommand(1);
  const auto commands = addCommands(app);
  auto* help = app.add_subcommand("help", "Print the help of spacearm, or of one command");
  std::string help_topic;
  help->add_option("command", help_topic, "The command (" + commandList() + ")");
  spacearm::cli::checkEveryNumber(app);

  if (const auto code = refusedFirstWord(app, argc, argv)) return *code;
  if (const auto code = parseEnds(app, argc, argv)) return *code;
  try {
    if (app.got_subcommand("help")) return printHelp(app, help_topic);
    for (const auto& [name, action] : commands)
      if (app.got_subcommand(name)) return action();
  } catch (const std::exception& e) {
    // Scenario errors, refused output folders and every other failure: one line each, with
    // what came from the user's files escaped (no escape sequence reaches the terminal).
    std::cerr << "spacearm: " << spacearm::base::terminalSafeLines(e.what()) << "\n";
    return 2;
  }
  return 2;
}
