#include "dartplan/core/thread_priority.hpp"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace dartplan {

bool lower_this_thread_priority() {
#if defined(__linux__)
  // On Linux a thread's nice value is its own: PRIO_PROCESS with a thread id sets it alone.
  constexpr int kLowest = 19;
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  return setpriority(PRIO_PROCESS, tid, kLowest) == 0;
#else
  return false;
#endif
}

}  // namespace dartplan
