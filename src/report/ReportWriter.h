// Writes the whole report from finished runs: data, figures, frames, pages, summary.json.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "graphics/plot/Fonts.h"
#include "graphics/render/RendererCache.h"
#include "model/ManipulatorParameters.h"
#include "report/CaseFolder.h"
#include "report/ReportInput.h"
#include "report/StageClock.h"
#include "scenario/Scenario.h"
#include "study/RobustnessStudy.h"

namespace spacearm::report {

// Called as each part is written: (what, stage), e.g. ("paper-step", "plot"); from several
// threads at once when jobs > 1; ("", "idle") when a thread has no more work.
using Progress = std::function<void(const std::string&, const std::string&)>;

// Writes a report under dir (the caller stages it, so a failure leaves the old report) from
// finished runs: it simulates nothing. Each part is written as soon as its runs are done, from
// any thread, each into its own files and its own slot of what the index needs, so the order in
// which the parts come changes no byte; finish() then writes the index and summary.json.
class ReportWriter {
 public:
  // What a thread draws with: its own FreeType faces, and the pool's one set of OSMesa contexts,
  // which the parts that render take in turn (each context holds tens of MB, and compiles its
  // shaders once), reused from case to case.
  struct ThreadResources {
    const graphics::plot::Fonts fonts;
    graphics::render::RendererCache* renderers = nullptr;
  };

  // Checks the case names (throws std::invalid_argument before anything is written). `input`
  // outlives the writer; the parts let go of the traces they no longer need.
  ReportWriter(ReportInput& input, std::filesystem::path dir, PartProgress progress);
  ~ReportWriter();
  ReportWriter(const ReportWriter&) = delete;
  ReportWriter& operator=(const ReportWriter&) = delete;

  // The parts, each once, after the runs it reads are done.
  void writeModelSection(ThreadResources& thread);  // input.model's runs (then let go)
  void writeFuzzySection(ThreadResources& thread);  // no run
  void writeSystemSection(std::size_t system, ThreadResources& thread);  // its runs (let go)
  // A study's system at its initial pose (no run; none in the paper's reproduction or
  // without frames).
  void writeSystemPicture(std::size_t system, ThreadResources& thread);
  // The study's runs and the cases' (their metrics).
  void writeRobustnessSection(ThreadResources& thread);
  // The comparison over every case and controller: every case's runs (their metrics).
  void writeComparison(ThreadResources& thread);
  // A case in three parts: its data, per-run figures, comparisons and resolved scenario; its
  // frames (its framed run: the paper's controller's, or the first that finished); then, after
  // both, its page. Each part reads the case's runs. After the page each run keeps only its
  // trace's last row (the claims audit reads the final S) and its metrics.
  void writeCaseData(std::size_t c, ThreadResources& thread);
  void writeCaseFrames(std::size_t c, ThreadResources& thread);
  void writeCasePage(std::size_t c);

  // After every part: the claims audit, index.html and summary.json. Returns
  // summary.json's content.
  nlohmann::json finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spacearm::report
