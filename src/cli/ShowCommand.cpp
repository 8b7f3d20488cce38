// `spacearm show`: print a scenario as it resolves, every default written out, as TOML.
#include <iostream>
#include <memory>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/ScenarioSource.h"
#include "scenario/ScenarioWriter.h"

namespace spacearm::cli {

namespace {

struct ShowOptions {
  std::string file;
  std::string embedded_case;
};

}  // namespace

Action addShowCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "show",
      "Print the resolved scenario (every default written out) as TOML that `run` and `report` "
      "read back to the same case; default: the built-in Table 4 defaults");
  auto o = std::make_shared<ShowOptions>();
  addScenarioOptions(*cmd, o->file, o->embedded_case);
  addQuietOption(*cmd);
  return [o] {
    const scenario::Scenario sc = resolveScenario(o->file, o->embedded_case);
    std::cout << scenario::resolvedScenarioToml(sc, /*say_origins=*/true);
    return 0;
  };
}

}  // namespace spacearm::cli
