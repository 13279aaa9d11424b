// The planner's helper threads (the proof of no plan, the sequential search) yield the cores to
// the interleaving search: their priority is their own, not the process's.

#include <gtest/gtest.h>

#include <thread>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "dartplan/core/thread_priority.hpp"

namespace dartplan::testing {
namespace {

#if defined(__linux__)
int this_thread_nice() { return getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid))); }

TEST(ThreadPriority, LowersTheCallingThreadAlone) {
  const int before = this_thread_nice();
  int lowered = before;
  bool done = false;
  std::thread helper([&] {
    done = lower_this_thread_priority();
    lowered = this_thread_nice();
  });
  helper.join();
  ASSERT_TRUE(done);
  EXPECT_EQ(lowered, 19);
  EXPECT_EQ(this_thread_nice(), before);  // the calling thread of the test keeps its own
}
#endif

}  // namespace
}  // namespace dartplan::testing
