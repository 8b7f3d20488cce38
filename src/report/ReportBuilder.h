// The whole reproduction report from finished runs: data, figures, frames, pages, summary.json.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioRun.h"
#include "sim/Trace.h"

namespace spacearm::report {

// One case: its scenario (and TOML text, for the hash) and a run per controller, in its order.
struct ReportCase {
  scenario::Scenario scenario;
  std::string toml;
  std::vector<scenario::ControllerRun> runs;
};

// The model section's evidence, measured by the caller with the same program: an open-loop case
// on both plants (equivalence) and a torque-free case on the free-floating plant (conservation).
struct ModelEvidence {
  std::string equivalence_case;
  sim::Trace free_floating, dem;
  std::string conservation_case;
  sim::Trace coast;
};

// A system other than the paper's: the cases that simulate it, and the same evidence measured on
// it (the "Beyond the paper" section).
struct SystemEvidence {
  model::ManipulatorParameters system;
  std::vector<std::string> cases;  // by name, in report order
  ModelEvidence evidence;
};

struct ReportInput {
  std::vector<ReportCase> cases;
  ModelEvidence model;                  // the paper's system
  std::vector<SystemEvidence> systems;  // every other system of the cases
};

// Called as each part is written: (what, stage), e.g. ("paper-step", "plot"); from several
// threads at once when jobs > 1; ("", "idle") when a thread has no more work.
using Progress = std::function<void(const std::string&, const std::string&)>;

// Writes everything under dir (the caller stages it, so a failure leaves the old report). The
// report reads the runs as data: it simulates nothing. Up to `jobs` cases are written at once.
// Returns summary.json's content.
nlohmann::json writeReport(const ReportInput& input, const std::filesystem::path& dir,
                           const Progress& progress, int jobs = 1);

}  // namespace spacearm::report
