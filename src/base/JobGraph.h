// Jobs with dependencies on a fixed set of threads: the report's simulations and writing in one
// pool.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace spacearm::base {

// Each job may wait for earlier ones. A free thread takes, of the jobs whose dependencies are
// done, the one of the lowest rank, then the earliest added. `State` is a thread's own (fonts,
// OpenGL contexts: what threads cannot share), made when the thread starts and destroyed when
// no job is left. A job that throws stops nothing but the jobs that wait for it (they are not
// run); once all are done, the exception of the earliest added job that threw is rethrown. Jobs
// of one exclusive group (> 0) never run at the same time: they share a resource that the
// threads hand on (one OpenGL context, whose memory two would double).
template <class State>
class JobGraph {
 public:
  using Id = std::size_t;
  using Job = std::function<void(State&)>;

  // A job runs after every job of `after` (earlier ids) is done, and never beside another job
  // of its `exclusive` group (0: none).
  Id add(int rank, Job job, const std::vector<Id>& after = {}, int exclusive = 0) {
    const Id id = nodes_.size();
    Node n;
    n.rank = rank;
    n.exclusive = exclusive;
    n.job = std::move(job);
    for (Id d : after) {
      if (d >= id)
        throw std::invalid_argument("JobGraph::add: a job can wait only for earlier jobs");
      nodes_[d].dependents.push_back(id);
      ++n.waiting_for;
    }
    nodes_.push_back(std::move(n));
    return id;
  }

  std::size_t size() const { return nodes_.size(); }

  // Runs every job on up to `threads` threads (the calling one among them).
  template <class MakeState>
  void run(int threads, MakeState&& make_state) {
    for (Id i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].waiting_for == 0) ready_.insert({nodes_[i].rank, i});
    left_ = nodes_.size();
    auto worker = [&] {
      auto state = make_state();
      for (;;) {
        Id i;
        {
          std::unique_lock<std::mutex> lock(mutex_);
          auto next = ready_.end();
          changed_.wait(lock, [&] {
            next = firstRunnable();
            return left_ == 0 || next != ready_.end();
          });
          if (next == ready_.end()) return;  // and left_ == 0: every job is done or skipped
          i = next->second;
          ready_.erase(next);
          if (nodes_[i].exclusive > 0) busy_.insert(nodes_[i].exclusive);
        }
        std::exception_ptr error;
        try {
          nodes_[i].job(*state);
        } catch (...) {
          error = std::current_exception();
        }
        finish(i, error);
      }
    };
    const std::size_t count =
        std::min<std::size_t>(std::max(threads, 1), std::max<std::size_t>(nodes_.size(), 1));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < count; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const Node& n : nodes_)
      if (n.error) std::rethrow_exception(n.error);
  }

 private:
  struct Node {
    int rank = 0;
    int exclusive = 0;
    Job job;
    std::vector<Id> dependents;
    std::size_t waiting_for = 0;
    std::exception_ptr error;
  };

  // The ready job of the lowest rank (then the earliest) whose exclusive group is free.
  typename std::set<std::pair<int, Id>>::iterator firstRunnable() {
    auto it = ready_.begin();
    while (it != ready_.end() && busy_.count(nodes_[it->second].exclusive)) ++it;
    return it;
  }

  // Marks job i done; its dependents become ready, or, when it failed, are skipped (with theirs).
  void finish(Id i, std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex_);
    nodes_[i].error = error;
    busy_.erase(nodes_[i].exclusive);
    --left_;
    std::vector<Id> skipped;
    for (Id d : nodes_[i].dependents) {
      if (error) {
        skipped.push_back(d);
      } else if (nodes_[d].waiting_for != kSkipped && --nodes_[d].waiting_for == 0) {
        ready_.insert({nodes_[d].rank, d});
      }
    }
    // A skipped job counts as done once, however many of its dependencies failed.
    while (!skipped.empty()) {
      const Id d = skipped.back();
      skipped.pop_back();
      if (nodes_[d].waiting_for == kSkipped) continue;
      nodes_[d].waiting_for = kSkipped;
      --left_;
      for (Id e : nodes_[d].dependents) skipped.push_back(e);
    }
    changed_.notify_all();
  }

  static constexpr std::size_t kSkipped = static_cast<std::size_t>(-1);
  std::vector<Node> nodes_;
  std::set<std::pair<int, Id>> ready_;
  std::set<int> busy_;  // the exclusive groups of the jobs running
  std::size_t left_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
};

}  // namespace spacearm::base
