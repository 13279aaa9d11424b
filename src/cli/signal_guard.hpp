#pragma once

// SIGINT and SIGTERM (what Ctrl-C, `timeout`, Slurm and benchmark runners send) as events the
// main thread waits for, instead of handlers that run anywhere: while a guard lives they are
// blocked in the thread that made it and in every thread started after, and wait_for() takes
// them. On destruction, signals still pending are taken too (the work they asked to stop is
// over) and the previous mask comes back. Another thread can wake the waiting one with wake()
// (SIGUSR1 to it), which wait_for() reports as kWake.

#include <chrono>
#include <optional>

#include <pthread.h>

#include <csignal>

namespace dartplan::cli {

class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  static constexpr int kWake = SIGUSR1;

  // The signal that came within `timeout`, if any.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  // Wakes the thread that made the guard from its wait_for(); safe from any thread.
  void wake() const;

 private:
  sigset_t watched_;
  sigset_t previous_;
  pthread_t waiter_;
};

}  // namespace dartplan::cli
