#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace dartplan::io {

// Progress lines on a stream (stderr), each stamped with the time since the logger was made and
// the process's resident memory: `[t=1.42s, 210MB] horizon 6: unsat (0.31s)`.
class Logger {
 public:
  enum class Level { kQuiet, kInfo };
  Logger(std::ostream& out, Level level) : out_(out), level_(level) {}

  void info(const std::string& message);
  double elapsed() const;

 private:
  std::ostream& out_;
  Level level_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace dartplan::io
