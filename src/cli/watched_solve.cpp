#include "watched_solve.hpp"

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

namespace dartplan::cli {

Watched run_watched(std::function<solve::SolveResult()> solve, std::function<void()> interrupt,
                    std::chrono::steady_clock::time_point hard_deadline, SignalGuard& signals) {
  struct Shared {
    std::atomic<bool> done{false};
    std::optional<solve::SolveResult> result;
    std::exception_ptr failure;
    std::mutex watch;      // held to wake the watch, and to stop watching
    bool watching = true;  // the watch (and `signals`) still exists
  };
  const auto shared = std::make_shared<Shared>();
  std::thread worker([shared, solve = std::move(solve), &signals] {
    try {
      shared->result = solve();
    } catch (...) {
      shared->failure = std::current_exception();
    }
    shared->done = true;
    const std::lock_guard<std::mutex> lock(shared->watch);
    if (shared->watching) signals.wake();
  });
  Watched watched;
  // The worker wakes the wait when it is done; the poll is only a safety net.
  constexpr auto kPoll = std::chrono::milliseconds(500);
  for (;;) {
    if (shared->done) {
      worker.join();
      watched.result = std::move(shared->result);
      watched.failure = shared->failure;
      return watched;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= hard_deadline) {
      {
        const std::lock_guard<std::mutex> lock(shared->watch);
        shared->watching = false;
      }
      worker.detach();
      watched.abandoned = true;
      return watched;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(hard_deadline - now) + std::chrono::milliseconds(1);
    const std::optional<int> signal = signals.wait_for(std::min<std::chrono::milliseconds>(kPoll, left));
    if (signal && *signal != SignalGuard::kWake) {
      watched.signalled = true;
      interrupt();
    }
  }
}

}  // namespace dartplan::cli
