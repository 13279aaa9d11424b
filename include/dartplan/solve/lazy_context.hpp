#pragma once

// A Z3 context made on first use: making one costs about 45 ms, and most tasks are answered by
// the bounds and the sequential search before any formula exists (all 200 published railway
// instances). It can be interrupted from another thread before, during and after it is made.

#include <z3++.h>

#include <memory>
#include <mutex>

namespace dartplan::solve {

class LazyContext {
 public:
  // The context, made now if it was not (with the process-wide Z3 settings made first).
  z3::context& get();
  // Interrupts the context's current and next checks, if it exists yet.
  void interrupt();

 private:
  std::mutex mutex_;
  std::unique_ptr<z3::context> context_;
};

}  // namespace dartplan::solve
