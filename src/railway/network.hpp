#pragma once

// Building blocks the generators share: adding points and segments, and routes by gauge.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dartplan/railway/instance.hpp"
#include "dartplan/railway/random.hpp"

namespace dartplan::railway {

std::uint32_t add_point(Instance& instance);
// Returns the segment's index.
std::size_t add_segment(Instance& instance, std::uint32_t low, std::uint32_t high, std::int64_t length, Gauges gauges,
                        bool connected = true);
// A new platform point on a spur from `at`, of the station `station`.
std::uint32_t add_platform(Instance& instance, std::size_t station, std::uint32_t at, std::int64_t length, Gauges gauges,
                           bool upward_into_platform = true);

// The only segment at `platform`, if it is the dead end of a spur.
std::optional<std::size_t> spur_of(const Instance& instance, std::uint32_t platform);

// Whether a vehicle of gauge `gauge` can get from `from` to `to` (turnouts may be switched).
// Segments in `closed` are unusable; so are blocked ones that cannot be cleared, and, with
// `avoid_blocked`, every blocked one.
bool route_exists(const Instance& instance, std::uint32_t from, std::uint32_t to, Gauges gauge, bool avoid_blocked,
                  const std::vector<bool>& closed = {});

// The paper's sampling ranges, in the instance's units.
inline std::int64_t sample_length(Random& rng) { return rng.between(150, 350); }           // U(15, 35) km
inline std::int64_t sample_train_speed(Random& rng) { return rng.between(1000, 1200); }    // U(1.0, 1.2) km/min
inline std::int64_t sample_slowdown(Random& rng) { return rng.between(150, 300); }         // U(0.15, 0.30)
inline std::int64_t sample_clear_time(Random& rng) { return rng.between(30, 600); }        // U(3, 60) min
inline std::int64_t sample_blockage_time(Random& rng) { return rng.between(20, 600); }     // U(2, 60) min
inline std::int64_t sample_boarding_time(Random& rng) { return rng.between(10, 50); }      // U(1, 5) min
inline std::int64_t sample_attach_time(Random& rng) { return rng.between(10, 150); }       // U(1, 15) min
inline constexpr std::int64_t kEngineSpeed = 1000;                                          // 1.0 km/min
inline Gauges sample_train_gauge(Random& rng) { return rng.chance(500) ? kBroad : kMeter; }

}  // namespace dartplan::railway
