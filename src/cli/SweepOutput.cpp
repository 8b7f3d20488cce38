// Writing a sweep's output folder.
#include "cli/SweepOutput.h"

#include "graphics/plot/Fonts.h"
#include "report/pages/SweepPage.h"
#include "sweep/SweepCsv.h"

namespace spacearm::cli {

std::vector<std::string> sweepEntries(bool page, bool csv) {
  std::vector<std::string> e = {"sweep.sqlite"};
  if (page) {
    e.push_back("index.html");
    for (const auto& m : report::sweepPageMetrics()) {
      e.push_back(m.key + ".png");
      e.push_back(m.key + ".svg");
      e.push_back(m.key + ".pdf");
    }
  }
  if (csv) e.push_back("runs.csv");
  return e;
}

void writeSweepOutput(OutputStaging& staging, const sweep::SweepData& data, bool page, bool csv) {
  const std::filesystem::path db = staging.dir() / "sweep.sqlite";
  sweep::writeSweepDatabase(db, data);
  const sweep::SweepData stored = sweep::readSweepDatabase(db);
  if (page) {
    const graphics::plot::Fonts fonts;
    const std::string html = report::writeSweepPage(
        stored, fonts, [&](const std::filesystem::path& rel, const std::string& bytes) {
          staging.write(rel, bytes);
        });
    staging.write("index.html", html);
  }
  if (csv) staging.write("runs.csv", sweep::runsCsv(stored));
}

bool csvFormat(const std::string& format) {
  return format == "csv";
}

}  // namespace spacearm::cli
