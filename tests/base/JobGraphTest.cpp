// The report's job pool: ranks, dependencies, exclusive groups, per-thread state, failures.
#include "base/JobGraph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace spacearm::base {
namespace {

struct Worker {
  int id = 0;
};

// One thread: jobs of a lower rank first, then in the order they were added, a job never before
// what it waits for.
TEST(JobGraph, OneThreadTakesTheLowestRankThenTheEarliest) {
  JobGraph<Worker> g;
  std::vector<std::string> order;
  const auto job = [&](const std::string& name) {
    return [&, name](Worker&) { order.push_back(name); };
  };
  const auto a = g.add(1, job("a"));
  g.add(2, job("sweep"));
  const auto b = g.add(1, job("b"));
  g.add(0, job("write a+b"), {a, b});
  g.add(0, job("fuzzy"));
  g.run(1, [] { return std::make_unique<Worker>(); });
  EXPECT_EQ(order, (std::vector<std::string>{"fuzzy", "a", "b", "write a+b", "sweep"}));
}

// Many threads: every job runs once, each after all it waits for; each thread has its own state,
// made once.
TEST(JobGraph, ManyThreadsRespectEveryDependency) {
  JobGraph<Worker> g;
  constexpr int kRuns = 200;
  std::vector<std::atomic<int>> done(kRuns + kRuns / 5);
  std::atomic<int> violations{0}, states{0};
  std::vector<JobGraph<Worker>::Id> runs;
  for (int i = 0; i < kRuns; ++i) runs.push_back(g.add(1, [&, i](Worker&) { done[i]++; }));
  for (int c = 0; c < kRuns / 5; ++c) {
    std::vector<JobGraph<Worker>::Id> after(runs.begin() + 5 * c, runs.begin() + 5 * c + 5);
    g.add(
        0,
        [&, c](Worker&) {
          for (int i = 5 * c; i < 5 * c + 5; ++i)
            if (done[i] != 1) ++violations;
          done[kRuns + c]++;
        },
        after);
  }
  g.run(4, [&] {
    auto w = std::make_unique<Worker>();
    w->id = states++;
    return w;
  });
  EXPECT_EQ(violations, 0);
  for (const auto& d : done) EXPECT_EQ(d, 1);
  EXPECT_LE(states, 4);
  EXPECT_GE(states, 1);
}

// An exclusive group: its jobs never overlap (counted while each sleeps, so that another thread
// would have the time to start one), while the jobs outside it go on beside them; every job runs.
TEST(JobGraph, JobsOfAnExclusiveGroupNeverOverlap) {
  JobGraph<Worker> g;
  std::atomic<int> inside{0}, most{0}, free_ran{0}, beside{0};
  for (int i = 0; i < 12; ++i)
    g.add(
        0,
        [&](Worker&) {
          const int now = ++inside;
          int seen = most.load();
          while (now > seen && !most.compare_exchange_weak(seen, now)) {
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          --inside;
        },
        {}, 1);
  for (int i = 0; i < 24; ++i)
    g.add(1, [&](Worker&) {
      if (inside > 0) ++beside;
      ++free_ran;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
  g.run(3, [] { return std::make_unique<Worker>(); });
  EXPECT_EQ(most, 1);
  EXPECT_EQ(free_ran, 24);
  // The group holds one thread at a time: the others take the free jobs meanwhile.
  EXPECT_GT(beside, 0);
}

// A failing job: what waits for it (and what waits for that) is not run, the rest is; the
// earliest failure is rethrown once all are done.
TEST(JobGraph, AFailureSkipsItsDependentsAndIsRethrown) {
  JobGraph<Worker> g;
  std::mutex m;
  std::vector<std::string> ran;
  const auto note = [&](const std::string& s) {
    std::lock_guard<std::mutex> lock(m);
    ran.push_back(s);
  };
  const auto bad = g.add(1, [](Worker&) { throw std::runtime_error("first"); });
  const auto good = g.add(1, [&](Worker&) { note("good"); });
  const auto mixed = g.add(0, [&](Worker&) { note("mixed"); }, {bad, good});
  g.add(0, [&](Worker&) { note("after mixed"); }, {mixed});
  g.add(1, [](Worker&) { throw std::runtime_error("second"); });
  g.add(0, [&](Worker&) { note("after good"); }, {good});
  try {
    g.run(2, [] { return std::make_unique<Worker>(); });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "first");
  }
  std::sort(ran.begin(), ran.end());
  EXPECT_EQ(ran, (std::vector<std::string>{"after good", "good"}));
}

TEST(JobGraph, AJobWaitsOnlyForEarlierOnes) {
  JobGraph<Worker> g;
  EXPECT_THROW(g.add(0, [](Worker&) {}, {0}), std::invalid_argument);
  g.run(2, [] { return std::make_unique<Worker>(); });  // nothing to do: returns
}

}  // namespace
}  // namespace spacearm::base
