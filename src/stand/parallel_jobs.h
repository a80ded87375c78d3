#pragma once
// Runs independent jobs on a few threads. Each job owns its simulation (its own mjModel
// and mjData), so results do not depend on the thread count or the schedule.
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace hongsim {

inline void run_parallel(int n_jobs, int n_threads, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (int i; !failed && (i = next++) < n_jobs;) {
      try {
        job(i);
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < n_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace hongsim
