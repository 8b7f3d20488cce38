// `spacearm list`: what the program knows by name: cases, controllers, figures and metrics.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "control/ControllerFactory.h"
#include "report/figures/RunFigureRegistry.h"
#include "scenario/EmbeddedScenarios.h"
#include "sim/MetricCatalog.h"

namespace spacearm::cli {

namespace {

const char* kSections[] = {"cases", "controllers", "figures", "metrics"};

// Rows of a name column padded to the longest name, then the rest.
void printRows(std::ostream& out, const std::vector<std::pair<std::string, std::string>>& rows) {
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  for (const auto& [name, rest] : rows) {
    if (rest.empty())
      out << "  " << name << "\n";
    else
      out << "  " << std::left << std::setw(static_cast<int>(width)) << name << "  " << rest
          << "\n";
  }
}

void printCases(std::ostream& out) {
  out << "Embedded cases (run --case NAME; the source of figure and frame):\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& e : scenario::embeddedScenarios())
    rows.push_back({e.name, scenario::embeddedScenario(e.name).description});
  printRows(out, rows);
}

void printControllers(std::ostream& out) {
  out << "Controllers (a scenario's controllers = [...]; --controller of figure and frame):\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const control::ControllerKind k : control::allControllerKinds())
    rows.push_back({control::nameOf(k), control::traitsOf(k).description});
  printRows(out, rows);
}

void printFigures(std::ostream& out) {
  out << "Per-run figures (spacearm figure SOURCE NAME; <case>/<controller>/NAME.png in a "
         "report):\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& f : report::runFigureRegistry())
    rows.push_back(
        {f.name, std::string(f.open_loop ? "[open loop] " : "[closed loop] ") + f.description});
  printRows(out, rows);
}

void printMetrics(std::ostream& out) {
  out << "Metrics (metrics.json; per joint under \"joints\" -> \"2\", \"3\", ...; "
         "docs/metrics.md):\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& m : sim::metricCatalog())
    rows.push_back({m.key, std::string(m.per_joint ? "[per joint] " : "[per run] ") + m.name +
                               " (" + (*m.unit ? m.unit : "1") + "): " + m.definition});
  for (const auto& m : sim::trackingMetricCatalog())
    rows.push_back({m.key, std::string("[per joint, moving reference] ") + m.name + " (" + m.unit +
                               "): " + m.definition});
  for (const auto& m : sim::limitMetricCatalog())
    rows.push_back({m.key, std::string("[per joint, with limits] ") + m.name + " (" +
                               (*m.unit ? m.unit : "1") + "): " + m.definition});
  for (const auto& m : sim::taskMetricCatalog())
    rows.push_back(
        {m.key, std::string("[per task run] ") + m.name + " (" + m.unit + "): " + m.definition});
  printRows(out, rows);
}

}  // namespace

Action addListCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "list", "Print the embedded cases, the controllers, the per-run figures and the metrics");
  auto section = std::make_shared<std::string>();
  cmd->add_option("section", *section, "Only one: cases, controllers, figures or metrics")
      ->check(CLI::IsMember({"cases", "controllers", "figures", "metrics"}));
  // Accepted as by every command; the list is the command's own output, so it is printed.
  addQuietOption(*cmd);
  return [section] {
    std::ostringstream out;
    bool first = true;
    for (const char* s : kSections) {
      if (!section->empty() && *section != s) continue;
      if (!first) out << "\n";
      first = false;
      const std::string name = s;
      if (name == "cases") printCases(out);
      if (name == "controllers") printControllers(out);
      if (name == "figures") printFigures(out);
      if (name == "metrics") printMetrics(out);
    }
    std::cout << out.str();
    return 0;
  };
}

}  // namespace spacearm::cli
