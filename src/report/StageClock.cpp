// Thread-seconds per stage.
#include "report/StageClock.h"

#include <cstdio>

namespace spacearm::report {

void StageClock::enter(const std::string& stage) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  auto& [current, since] = threads_[std::this_thread::get_id()];
  if (!current.empty()) add(current, now - since);
  current = stage == "idle" ? std::string() : stage;
  since = now;
}

void StageClock::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  for (auto& [id, open] : threads_)
    if (!open.first.empty()) add(open.first, now - open.second), open.first.clear();
}

std::string StageClock::summary() const {
  std::string out;
  for (const auto& [stage, seconds] : totals_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s %.2f s", out.empty() ? "" : ", ", stage.c_str(), seconds);
    out += buf;
  }
  return out;
}

void StageClock::add(const std::string& stage, Clock::duration d) {
  for (auto& [name, seconds] : totals_)
    if (name == stage) {
      seconds += std::chrono::duration<double>(d).count();
      return;
    }
  totals_.emplace_back(stage, std::chrono::duration<double>(d).count());
}

}  // namespace spacearm::report
