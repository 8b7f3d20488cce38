// `spacearm figure`: one of the report's per-run figures, from a scenario or a run folder.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "base/JoinedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/FileOutput.h"
#include "cli/RunSource.h"
#include "graphics/plot/Layout.h"
#include "graphics/plot/Output.h"
#include "report/figures/RunFigureRegistry.h"

namespace spacearm::cli {

namespace {

struct FigureOptions {
  std::string source, name, controller, format, out;
  double width = 0, height = 0;  // pt; 0: the report's size
  double max_wall = kDefaultMaxWall;
};

// The format: --format, else the extension of --out, else png.
std::string formatOf(const FigureOptions& o) {
  const std::string ext = std::filesystem::path(o.out).extension().string();
  const std::string from_out = ext == ".png" || ext == ".svg" || ext == ".pdf" ? ext.substr(1) : "";
  if (!o.format.empty() && !from_out.empty() && o.format != from_out)
    throw std::runtime_error("--format " + o.format + " and --out " + o.out + " disagree");
  return !o.format.empty() ? o.format : !from_out.empty() ? from_out : "png";
}

// Sets the figure's size: the width as given, the height by scaling every panel alike (the title
// and margins keep their size).
void resize(graphics::plot::Figure& fig, const graphics::plot::Fonts& fonts, double width,
            double height) {
  if (width > 0) fig.width = width;
  if (height <= 0) return;
  double panels = 0;
  for (const auto& p : fig.panels) panels += p.height;
  const double fixed = graphics::plot::layoutFigure(fig, fonts).height - panels;
  const double scale = (height - fixed) / panels;
  // Below 80 pt per panel (at the default 220) the axis labels overlap.
  if (!(scale * 220 >= 80))
    throw std::runtime_error("--height " + sim::formatNumber(height) + ": too small for " +
                             std::to_string(fig.panels.size()) + " panels (at least " +
                             sim::formatNumber(std::ceil(fixed + panels * 80 / 220)) + " pt)");
  for (auto& p : fig.panels) p.height *= scale;
}

int drawFigure(const FigureOptions& o) {
  // The name and the output are checked before anything is run.
  const auto& figures = report::runFigureRegistry();
  const bool known =
      std::any_of(figures.begin(), figures.end(), [&](const auto& f) { return f.name == o.name; });
  if (!known) {
    const std::string names = base::joined(figures, ", ", [](const auto& f) { return f.name; });
    std::cerr << "spacearm: figure: no figure '" << o.name << "'; the per-run figures: " << names
              << "\n";
    return 2;
  }
  const std::string format = formatOf(o);
  const std::filesystem::path file = outputFile(o.out, o.name + "." + format);
  const SourcedRun run = sourceRun(o.source, o.controller, o.max_wall);
  if (!run.ok) {
    std::cerr << "spacearm: figure: " << run.scenario.name << " / " << run.controller << " failed ("
              << run.failure << "): the report draws no figure of it\n";
    return 1;
  }
  const graphics::plot::Fonts fonts;
  graphics::plot::Figure fig;
  try {
    fig = report::drawRunFigure(o.name, run.scenario, run.controller, run.trace);
  } catch (const std::invalid_argument& e) {
    std::cerr << "spacearm: figure: " << e.what() << "\n";
    return 2;
  }
  resize(fig, fonts, o.width, o.height);
  writeOutputFile(file, format == "svg"   ? graphics::plot::renderSvg(fig, fonts)
                        : format == "pdf" ? graphics::plot::renderPdf(fig, fonts)
                                          : graphics::plot::renderPng(fig, fonts));
  info() << "spacearm: " << run.scenario.name << " / " << run.controller << ": " << o.name << " -> "
         << outputName(file) << "\n";
  return 0;
}

}  // namespace

Action addFigureCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "figure",
      "Draw one of the report's per-run figures (same drawing, same bytes at the default size) "
      "from a scenario (run here) or a run folder of `run` or `report` (read, not rerun)");
  auto o = std::make_shared<FigureOptions>();
  cmd->add_option("source", o->source,
                  "Scenario file, embedded case name, run folder (holding trace.csv) or case "
                  "folder (holding scenario.toml and <controller>/trace.csv)")
      ->required();
  cmd->add_option("name", o->name, "The figure, by its file name in the report (spacearm list)")
      ->required();
  cmd->add_option("--controller", o->controller,
                  "The run's law (default: fsmpid when the scenario lists it, else its first)");
  cmd->add_option("--format", o->format, "png (default), svg or pdf")
      ->check(CLI::IsMember({"png", "svg", "pdf"}));
  cmd->add_option("--width", o->width, "Figure width in pt (the PNG has 2 pixels per pt)")
      ->check(CLI::Range(200.0, 4000.0));
  cmd->add_option("--height", o->height,
                  "Figure height in pt: the panels are stretched alike (default: the report's)")
      ->check(CLI::Range(100.0, 8000.0));
  cmd->add_option("--out", o->out,
                  "Output file, a folder for NAME.FORMAT, or - for the standard output (default: "
                  "NAME.FORMAT here)");
  addMaxWallOption(*cmd, o->max_wall);
  addQuietOption(*cmd);
  return [o] { return drawFigure(*o); };
}

}  // namespace spacearm::cli
