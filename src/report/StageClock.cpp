// Thread-seconds per stage.
#include "report/StageClock.h"

#include <cstdio>

namespace spacearm::report {

const char* stageName(ReportStage stage) {
  switch (stage) {
    case ReportStage::Simulate:
      return "simulate";
    case ReportStage::Plot:
      return "plot";
    case ReportStage::Compare:
      return "compare";
    case ReportStage::Render:
      return "render";
    case ReportStage::Write:
      return "write";
    case ReportStage::Idle:
      return "idle";
  }
  return "";
}

void StageClock::enter(ReportStage stage) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  auto& [current, since] = threads_[std::this_thread::get_id()];
  if (current) add(*current, now - since);
  current.reset();
  if (stage != ReportStage::Idle)
    current = stage == ReportStage::Compare ? ReportStage::Plot : stage;
  since = now;
}

void StageClock::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  for (auto& [id, open] : threads_)
    if (open.first) add(*open.first, now - open.second), open.first.reset();
}

std::string StageClock::summary() const {
  std::string out;
  for (const auto& [stage, seconds] : totals_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s %.2f s", out.empty() ? "" : ", ", stageName(stage),
                  seconds);
    out += buf;
  }
  return out;
}

void StageClock::add(ReportStage stage, Clock::duration d) {
  for (auto& [which, seconds] : totals_)
    if (which == stage) {
      seconds += std::chrono::duration<double>(d).count();
      return;
    }
  totals_.emplace_back(stage, std::chrono::duration<double>(d).count());
}

}  // namespace spacearm::report
