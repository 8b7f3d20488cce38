// `spacearm frame`: one arm frame of a run at a given time, as the report renders its frames.
#include <cmath>
#include <iostream>
#include <memory>

#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/FileOutput.h"
#include "cli/RunSource.h"
#include "graphics/raster/Png.h"
#include "graphics/render/Filmstrip.h"
#include "report/frames/ArmFrames.h"
#include "report/frames/CaseFrames.h"

namespace spacearm::cli {

namespace {

struct FrameOptions {
  std::string source, controller, out;
  double time = NAN;
  double max_wall = kDefaultMaxWall;
};

int drawFrame(const FrameOptions& o) {
  // --out is checked before anything is run (the default name waits for the row's time).
  const std::filesystem::path checked = outputFile(o.out, "frame.png");
  if (checked != kStandardOutput && checked.extension() != ".png") {
    std::cerr << "spacearm: frame: --out " << o.out << ": a frame is a PNG (name it .png)\n";
    return 2;
  }
  const SourcedRun run = sourceRun(o.source, o.controller, o.max_wall);
  if (!run.ok) {
    std::cerr << "spacearm: frame: " << run.scenario.name << " / " << run.controller << " failed ("
              << run.failure << "): the report draws no frame of it\n";
    return 1;
  }
  const std::vector<double>& t = run.trace.column("t");
  if (t.empty() || !(o.time >= t.front() && o.time <= t.back())) {
    std::cerr << "spacearm: frame: --time " << sim::formatNumber(o.time) << " is outside the run ("
              << (t.empty()
                      ? "no rows"
                      : sim::formatNumber(t.front()) + " to " + sim::formatNumber(t.back()) + " s")
              << ")\n";
    return 2;
  }
  // As the report picks its rows (the earlier of two equally near; at a jump's two rows at one
  // instant, the first): frames pose recorded states, none is interpolated.
  const std::size_t row = graphics::render::nearestSamples(t, {o.time}).front();
  const std::filesystem::path file =
      outputFile(o.out, run.controller + "-frame-" + sim::formatNumber(t[row]) + "s.png");
  const report::ArmFrames frames(run.scenario.system, run.trace,
                                 report::caseFrameOptions(run.scenario));
  writeOutputFile(file, graphics::raster::encodePng(frames.frame(row)));
  info() << "spacearm: " << run.scenario.name << " / " << run.controller << ": row " << row
         << " (t = " << sim::formatNumber(t[row]) << " s) -> " << outputName(file) << "\n";
  return 0;
}

}  // namespace

Action addFrameCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "frame",
      "Render one arm frame of a run (the free-floating system beside its DEM, as the report's "
      "frames) at the recorded instant nearest --time; not interpolated");
  auto o = std::make_shared<FrameOptions>();
  cmd->add_option("source", o->source,
                  "Scenario file, embedded case name, run folder or case folder (as `figure`)")
      ->required();
  cmd->add_option("--time", o->time,
                  "Time in s, within the run; the trace row nearest it is drawn, not "
                  "interpolated (the earlier of two equally near; of a jump's two rows, the first)")
      ->required();
  cmd->add_option("--controller", o->controller,
                  "The run's law (default: fsmpid when the scenario lists it, else its first)");
  cmd->add_option("--out", o->out,
                  "Output PNG, a folder for it, or - for the standard output (default: "
                  "CONTROLLER-frame-Ts.png here)");
  addMaxWallOption(*cmd, o->max_wall);
  addQuietOption(*cmd);
  return [o] { return drawFrame(*o); };
}

}  // namespace spacearm::cli
