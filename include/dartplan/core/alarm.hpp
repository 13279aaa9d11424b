#pragma once

// Runs an action on its own thread once a time has passed, unless it is destroyed first.
// The planner interrupts Z3 with it and the CLI enforces its time limit with it.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace dartplan {

class Alarm {
 public:
  Alarm(double seconds, std::function<void()> ring)
      : deadline_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(seconds))),
        thread_([this, ring = std::move(ring)] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (!cancelled_signal_.wait_until(lock, deadline_, [this] { return cancelled_; })) ring();
        }) {}
  ~Alarm() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      cancelled_ = true;
    }
    cancelled_signal_.notify_one();
    thread_.join();
  }
  Alarm(const Alarm&) = delete;
  Alarm& operator=(const Alarm&) = delete;

 private:
  std::chrono::steady_clock::time_point deadline_;
  std::mutex mutex_;
  std::condition_variable cancelled_signal_;
  bool cancelled_ = false;
  std::thread thread_;  // last: it starts once the rest exists
};

}  // namespace dartplan
