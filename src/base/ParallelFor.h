// The report's one way of spreading work over threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace spacearm::base {

// Calls body(i, state) for every i in [0, n), on up to `threads` threads (the calling one among
// them), each taking the next index not yet taken; `state` is the thread's own, made by
// make_state() when the thread starts and destroyed when it has no more work (e.g. fonts and
// OpenGL contexts, which threads cannot share). An exception stops nothing else; after all are
// done, the one of the lowest index is rethrown.
template <class MakeState, class Body>
void parallelFor(std::size_t n, int threads, MakeState&& make_state, Body&& body) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    auto state = make_state();
    for (std::size_t i; (i = next++) < n;) {
      try {
        body(i, state);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t count =
      std::min<std::size_t>(std::max(threads, 1), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < count; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace spacearm::base
