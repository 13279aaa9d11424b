#pragma once

#include <cstddef>

namespace dartplan {

// Resident memory of this process now, in bytes (0 where the system does not say).
std::size_t current_memory_bytes();
// Peak resident memory of this process in bytes (VmHWM), 0 where the system does not say.
std::size_t peak_memory_bytes();
// Starts a new peak measurement (Linux: writes 5 to /proc/self/clear_refs); false if it cannot,
// in which case peak_memory_bytes() keeps reporting the peak since the process started.
bool reset_peak_memory();

}  // namespace dartplan
