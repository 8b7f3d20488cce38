// Wall time per stage of a report (simulate, plot, render, write), summed over its threads.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace spacearm::report {

// Each enter() closes the calling thread's stage before it. Stages that run in several threads at
// once add up their threads' times (thread-seconds).
class StageClock {
 public:
  using Clock = std::chrono::steady_clock;
  // "idle": the thread has run out of work.
  void enter(const std::string& stage);
  // Closes every thread's stage.
  void stop();
  // "simulate 7.80 s, plot 1.90 s, ...", in the order the stages were first entered.
  std::string summary() const;

 private:
  void add(const std::string& stage, Clock::duration d);
  std::mutex mutex_;
  std::map<std::thread::id, std::pair<std::string, Clock::time_point>> threads_;
  std::vector<std::pair<std::string, double>> totals_;
};

}  // namespace spacearm::report
