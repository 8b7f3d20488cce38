// Wall time per stage of a report (simulate, plot, render, write), summed over its threads.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace spacearm::report {

// What a thread of the report is doing. Compare (a case's comparison figures) is clocked as
// Plot; Idle: the thread has run out of work.
enum class ReportStage { Simulate, Plot, Compare, Render, Write, Idle };

// "simulate", "plot", "compare", ...: the stage's word in progress lines and the summary.
const char* stageName(ReportStage stage);

// Each enter() closes the calling thread's stage before it. Stages that run in several threads at
// once add up their threads' times (thread-seconds).
class StageClock {
 public:
  using Clock = std::chrono::steady_clock;
  void enter(ReportStage stage);
  // Closes every thread's stage.
  void stop();
  // "simulate 7.80 s, plot 1.90 s, ...", in the order the stages were first entered.
  std::string summary() const;

 private:
  void add(ReportStage stage, Clock::duration d);
  std::mutex mutex_;
  std::map<std::thread::id, std::pair<std::optional<ReportStage>, Clock::time_point>> threads_;
  std::vector<std::pair<ReportStage, double>> totals_;
};

}  // namespace spacearm::report
