// `spacearm compare`: two reports (or run outputs), what moved beyond tolerance; exit 0, 1 or 2.
#include <iostream>
#include <memory>

#include "base/QuotedText.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "cli/OutputStaging.h"
#include "compare/CompareError.h"
#include "compare/CompareOutput.h"
#include "compare/CompareReports.h"

namespace spacearm::cli {

namespace {

struct CompareOptions {
  std::string baseline, changed;
  std::string out;  // empty: no page
  bool force = false;
  double rtol = 1e-6, atol = 1e-9;
  int image_tolerance = 0;
  double image_share = 0;
  std::string tolerances_file;
  bool quiet = false;
};

int compare(const CompareOptions& o) {
  namespace cmp = spacearm::compare;
  try {
    cmp::ToleranceSettings tolerances =
        cmp::commandLineTolerances(o.rtol, o.atol, o.image_tolerance, o.image_share);
    if (!o.tolerances_file.empty()) cmp::readToleranceFile(o.tolerances_file, tolerances);
    // The output folder is checked before the work, and replaced only when it is done.
    std::unique_ptr<OutputStaging> staging;
    if (!o.out.empty())
      staging = std::make_unique<OutputStaging>(
          o.out, cmp::comparisonEntries(), o.force,
          std::vector<std::filesystem::path>{o.baseline, o.changed});
    const cmp::Comparison c = cmp::compareReports(o.baseline, o.changed, tolerances);
    if (staging) {
      for (const auto& [path, bytes] : cmp::comparisonFiles(c)) staging->write(path, bytes);
      staging->commit();
    }
    // Metric names and claims come from the reports read: escaped like every echoed text.
    if (!o.quiet) std::cout << base::terminalSafeLines(cmp::comparisonText(c));
    return c.moved() ? 1 : 0;
  } catch (const cmp::CompareError& e) {
    // The message may quote a hostile file's bytes: echoed with its control characters escaped.
    std::cerr << "spacearm: compare: " << base::terminalSafe(e.what()) << "\n";
    return 2;
  }
}

}  // namespace

Action addCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare",
      "Compare two reports (or run outputs): metrics, traces, claims and images; exit 0 when "
      "nothing moved beyond tolerance, 1 when something did, 2 on bad input");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("baseline", o->baseline, "The baseline report or run output folder")->required();
  cmd->add_option("new", o->changed, "The new report or run output folder")->required();
  addOutputOptions(*cmd, o->out, o->force, "none: no page, the table and the exit status only");
  cmd->add_option("--rtol", o->rtol, "Relative tolerance of numbers (default 1e-6)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--atol", o->atol, "Absolute tolerance of numbers (default 1e-9)")
      ->check(CLI::Range(0.0, 1e12));
  cmd->add_option("--image-tolerance", o->image_tolerance,
                  "Largest channel difference (0 to 255) of a pixel that does not count as "
                  "differing (default 0)")
      ->check(CLI::Range(0, 255));
  cmd->add_option("--image-share", o->image_share,
                  "Share of an image's pixels that may differ (0 to 1, default 0)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--tolerances", o->tolerances_file,
                  "A TOML file of tolerances per metric, trace column and for images");
  cmd->add_flag("--quiet,-q", o->quiet, "Print nothing; the exit status says it");
  return [o] { return compare(*o); };
}

}  // namespace spacearm::cli
