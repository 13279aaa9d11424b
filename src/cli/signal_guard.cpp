#include "signal_guard.hpp"

#include <pthread.h>

#include <cerrno>
#include <ctime>

namespace dartplan::cli {

SignalGuard::SignalGuard() {
  sigemptyset(&watched_);
  sigaddset(&watched_, SIGINT);
  sigaddset(&watched_, SIGTERM);
  sigaddset(&watched_, kWake);
  waiter_ = pthread_self();
  pthread_sigmask(SIG_BLOCK, &watched_, &previous_);
}

SignalGuard::~SignalGuard() {
  while (wait_for(std::chrono::milliseconds(0))) {
  }
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

std::optional<int> SignalGuard::wait_for(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count();
  const timespec wait{static_cast<time_t>(ms / 1000), static_cast<long>((ms % 1000) * 1'000'000)};
  for (;;) {
    const int signal = sigtimedwait(&watched_, nullptr, &wait);
    if (signal > 0) return signal;
    if (errno != EINTR) return std::nullopt;  // EAGAIN: none came
  }
}

void SignalGuard::wake() const { pthread_kill(waiter_, kWake); }

}  // namespace dartplan::cli
