// spacearm: the command line.
#include <malloc.h>

#include <iostream>
#include <sstream>

#include "base/Provenance.h"
#include "base/QuotedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "scenario/ScenarioError.h"

namespace {

constexpr const char* kCommands[] = {"dem",     "run",    "fuzzy", "report", "show",
                                     "compare", "figure", "frame", "list",   "sweep",
                                     "merge",   "tune",   "help"};

std::string commandList() {
  std::string out;
  for (const char* c : kCommands) out += (out.empty() ? "" : ", ") + std::string(c);
  return out;
}

bool isCommand(const std::string& s) {
  for (const char* c : kCommands)
    if (s == c) return true;
  return false;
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
  spacearm::cli::Action dem = spacearm::cli::addDemCommand(app);
  spacearm::cli::Action run = spacearm::cli::addRunCommand(app);
  spacearm::cli::Action fuzzy = spacearm::cli::addFuzzyCommand(app);
  spacearm::cli::Action report = spacearm::cli::addReportCommand(app);
  spacearm::cli::Action show = spacearm::cli::addShowCommand(app);
  spacearm::cli::Action compare = spacearm::cli::addCompareCommand(app);
  spacearm::cli::Action figure = spacearm::cli::addFigureCommand(app);
  spacearm::cli::Action frame = spacearm::cli::addFrameCommand(app);
  spacearm::cli::Action list = spacearm::cli::addListCommand(app);
  spacearm::cli::Action sweep = spacearm::cli::addSweepCommand(app);
  spacearm::cli::Action merge = spacearm::cli::addMergeCommand(app);
  spacearm::cli::Action tune = spacearm::cli::addTuneCommand(app);
  auto* help = app.add_subcommand("help", "Print the help of spacearm, or of one command");
  std::string help_topic;
  help->add_option("command", help_topic, "The command (" + commandList() + ")");
  spacearm::cli::checkEveryNumber(app);

  // What CLI11 would answer with "A subcommand is required": name what is wrong instead.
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
  try {
    if (app.got_subcommand("help")) {
      if (help_topic.empty()) {
        // app.help() would show the chosen subcommand's (help's own) help: the program's instead.
        std::cout << app.get_formatter()->make_help(&app, app.get_name(),
                                                    CLI::AppFormatMode::Normal);
        return 0;
      }
      if (!isCommand(help_topic)) {
        std::cerr << "spacearm: help: unknown command '" << help_topic
                  << "' (commands: " << commandList() << ")\n";
        return 2;
      }
      std::cout << app.get_subcommand(help_topic)->help();
      return 0;
    }
    if (app.got_subcommand("dem")) return dem();
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("fuzzy")) return fuzzy();
    if (app.got_subcommand("report")) return report();
    if (app.got_subcommand("show")) return show();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("figure")) return figure();
    if (app.got_subcommand("frame")) return frame();
    if (app.got_subcommand("list")) return list();
    if (app.got_subcommand("sweep")) return sweep();
    if (app.got_subcommand("merge")) return merge();
    if (app.got_subcommand("tune")) return tune();
  } catch (const std::exception& e) {
    // Scenario errors, refused output folders and every other failure: one line each, with
    // what came from the user's files escaped (no escape sequence reaches the terminal).
    std::cerr << "spacearm: " << spacearm::base::terminalSafeLines(e.what()) << "\n";
    return 2;
  }
  return 2;
}
