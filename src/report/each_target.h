#pragma once
// The report writers' one parallel loop: work on each of n targets, on every
// core, each worker with state of its own. Results go to index-addressed
// slots, so the output is the same as a serial loop's, in target order.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace polyaudit {

/// Calls work(state, t) for every t in [0, n), on up to one thread per core;
/// each thread has its own default-constructed State.
template <class State, class Work>
void for_each_target(std::size_t n, Work work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    State state;
    for (std::size_t t = next++; t < n; t = next++) work(state, t);
  };
  std::vector<std::thread> workers(std::min<std::size_t>(n, std::max(1u, std::thread::hardware_concurrency())));
  for (std::thread& w : workers) w = std::thread(worker);
  for (std::thread& w : workers) w.join();
}

}  // namespace polyaudit
