// The TOML schema of a scenario file: its top-level keys, read table by table with located
// errors (the tables' readers are in *Readers.cpp).
#include "scenario/ScenarioLoader.h"

#include "scenario/CaseName.h"
#include "scenario/ControlReaders.h"
#include "scenario/DisturbanceReaders.h"
#include "scenario/JointInputReaders.h"
#include "scenario/LocatedToml.h"
#include "scenario/SettingsReaders.h"
#include "scenario/SystemReaders.h"
#include "scenario/TaskReaders.h"

#include <toml++/toml.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spacearm::scenario {

namespace {

// Keys that only one kind of run reads are errors in a scenario without that kind of run:
// prescribed torques need the open-loop run, references and the rest need a controller.
void checkModeKeys(const LocatedTable& top, const Scenario& sc) {
  const bool open_loop = std::find(sc.controllers.begin(), sc.controllers.end(),
                                   control::ControllerKind::OpenLoop) != sc.controllers.end();
  const bool closed_loop = sc.controllers.size() > (open_loop ? 1u : 0u);
  if (!open_loop && top.has("torque"))
    top.fail("torque",
             "prescribed torques only drive the \"open-loop\" run, which `controllers` does not "
             "list (add \"open-loop\" to it, or remove [[torque]])");
  if (!closed_loop)
    for (const char* key : {"reference", "disturbance", "control", "estimate", "sweep"})
      if (top.has(key))
        top.fail(key, std::string("only applies to closed-loop runs, and `controllers` lists "
                                  "none (e.g. controllers = [\"fsmpid\"])"));
}

// The case's name (checked to be a safe folder name), where it is set, and its description.
void readIdentity(const LocatedTable& top, Scenario& sc) {
  sc.name = top.string("name", "");
  if (const toml::node* n = top.node("name")) {
    sc.name_line = static_cast<int>(n->source().begin.line);
    sc.name_column = static_cast<int>(n->source().begin.column);
    if (const auto problem = caseNameProblem(sc.name)) top.fail("name", *problem);
  }
  sc.description = top.string("description", "");
}

plant::PlantKind readPlantKind(const LocatedTable& top) {
  const std::string plant = top.string("plant", "free-floating");
  if (plant == "free-floating") return plant::PlantKind::FreeFloating;
  if (plant != "dem")
    top.fail("plant", "must be \"free-floating\" or \"dem\" (got \"" + plant + "\")");
  return plant::PlantKind::Dem;
}

Scenario readScenario(const toml::table& root, const std::string& file) {
  const LocatedTable top(root, "", file);
  top.allowOnly({"name", "description", "plant", "duration", "output_interval", "integrator",
                 "system", "initial", "torque", "controllers", "reference", "disturbance",
                 "control", "estimate", "task", "report", "sweep"});
  Scenario sc;
  sc.source = file;
  readIdentity(top, sc);
  sc.plant = readPlantKind(top);
  readRun(top, sc.run);
  // The system first: the number of its joints sizes everything per joint below.
  if (auto sys = top.table("system")) sc.system = readSystem(*sys, sc.urdf);
  const int n = sc.system.armLinkCount();
  if (auto init = top.table("initial")) readInitial(*init, n, sc.initial);
  readControllers(top, sc);
  checkModeKeys(top, sc);
  sc.torques = readTorques(top, sc.system);
  sc.references = readReferences(top, sc.system, sc.initial.q, sc.reference_origins);
  sc.disturbances = readDisturbances(top, sc.system, sc.plant);
  if (auto c = top.table("control")) readControl(*c, sc);
  chooseIntegrator(top, sc);
  if (auto e = top.table("estimate")) sc.estimate = readEstimate(*e, sc.system, sc.estimate_urdf);
  sc.task = readTask(top, sc);
  if (auto r = top.table("report")) readReportSettings(*r, sc);
  if (auto s = top.table("sweep")) sc.sweep = readSweepSettings(*s);
  return sc;
}

}  // namespace

Scenario parseScenario(std::string_view text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(source_name, static_cast<int>(e.source().begin.line),
                        static_cast<int>(e.source().begin.column), "",
                        std::string(e.description()));
  }
  Scenario sc = readScenario(root, source_name);
  if (sc.name.empty()) sc.name = caseNameFromFile(source_name);
  return sc;
}

Scenario loadScenarioFile(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw ScenarioError(path, 0, 0, "", "no such file");
  if (std::filesystem::is_directory(status))
    throw ScenarioError(path, 0, 0, "", "is a directory, not a scenario file");
  if (!std::filesystem::is_regular_file(status))
    throw ScenarioError(path, 0, 0, "", "is not a regular file");
  if (std::filesystem::file_size(path, ec) > (1u << 20))
    throw ScenarioError(path, 0, 0, "", "is over 1 MiB: not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot be read (permission denied?)");
  std::ostringstream s;
  s << in.rdbuf();
  return parseScenario(s.str(), path);
}

}  // namespace spacearm::scenario
