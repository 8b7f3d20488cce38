// spacearm: the command line.
#include <malloc.h>

#include <iostream>

#include "cli/Commands.h"
#include "scenario/ScenarioError.h"

int main(int argc, char** argv) {
  // Frames, figures and traces are buffers of a few MB, made and freed by the hundred: kept in
  // the heap instead of mmap'd and returned each time, they cost no page faults on reuse
  // (about a second of system time over the default report).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{
      "spacearm: free-floating space manipulator, its DEM, and the controllers of "
      "Kharabian (2014)"};
  app.require_subcommand(1);
  spacearm::cli::Action dem = spacearm::cli::addDemCommand(app);
  spacearm::cli::Action run = spacearm::cli::addRunCommand(app);
  spacearm::cli::Action fuzzy = spacearm::cli::addFuzzyCommand(app);
  spacearm::cli::Action report = spacearm::cli::addReportCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (app.got_subcommand("dem")) return dem();
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("fuzzy")) return fuzzy();
    if (app.got_subcommand("report")) return report();
  } catch (const spacearm::scenario::ScenarioError& e) {
    std::cerr << "spacearm: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "spacearm: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
