#include "dartplan/io/logger.hpp"

#include <fmt/format.h>

#include "dartplan/core/resource_usage.hpp"

namespace dartplan::io {

double Logger::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Logger::info(const std::string& message) {
  if (level_ == Level::kQuiet) return;
  out_ << fmt::format("[t={:.2f}s, {}MB] {}\n", elapsed(), current_memory_bytes() / 1000000, message) << std::flush;
}

}  // namespace dartplan::io
