#pragma once

// A DART railway instance as a network and its rolling stock, before it is written as PDDL
// (pddl_writer.hpp). Quantities are integers in fixed units so that generation is exact and
// the same on every platform: lengths in 0.1 km, speeds in 0.001 km/min, times in 0.1 min,
// slowdown factors in 0.001.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dartplan::railway {

enum Gauges : std::uint8_t { kBroad = 1, kMeter = 2, kDual = 3 };
const char* gauge_name(Gauges single);  // "broad" or "meter"

// A track segment between two points; `low` to `high` is "upward".
struct Segment {
  std::uint32_t low = 0;
  std::uint32_t high = 0;
  std::int64_t length = 0;  // 0.1 km
  Gauges gauges = kDual;
  bool connected = true;  // false: the inactive branch of a turnout
  std::int64_t slowdown = 0;  // 0.001
  bool blocked = false;
  std::optional<std::int64_t> clear_time;  // 0.1 min; a blocked segment without one cannot be cleared
};

// A turnout at `point` choosing between the segments to `active` (connected) and `inactive`.
struct Junction {
  std::uint32_t point = 0;
  std::uint32_t active = 0;
  std::uint32_t inactive = 0;
};

struct Station {
  std::string name;
  std::vector<std::uint32_t> platforms;
};

// The train must stand at `platform` (of `station`) for its boarding time.
struct Stop {
  std::uint32_t station = 0;
  std::uint32_t platform = 0;
  std::int64_t boarding_time = 10;  // 0.1 min
};

struct Train {
  std::string name;
  Gauges gauge = kBroad;
  std::int64_t speed = 1000;  // 0.001 km/min
  std::uint32_t origin = 0;
  std::uint32_t destination = 0;
  bool going_up = true;
  std::vector<Stop> stops;  // the destination's platform is usually the last
  std::optional<std::int64_t> blockage_time;  // blocked at its origin for this long (0.1 min)
  bool engine_failed = false;  // at its origin; needs a rescue engine
};

struct Engine {
  std::string name;
  Gauges gauge = kBroad;
  std::int64_t speed = 1000;
  std::uint32_t at = 0;
  bool going_up = false;
  std::int64_t attach_time = 20;  // 0.1 min
};

struct Instance {
  std::string name;
  std::vector<std::string> points;
  std::vector<Segment> segments;
  std::vector<Junction> junctions;
  std::vector<Station> stations;
  std::vector<Train> trains;
  std::vector<Engine> engines;
  std::int64_t turnout_time = 10;  // 0.1 min
};

// The columns of the paper's benchmark tables, and a few more.
struct InstanceStats {
  std::size_t trains = 0, stations = 0, points = 0, junctions = 0, segments = 0;
  std::size_t blocked_trains = 0, blocked_tracks = 0, engine_failures = 0, slowdowns = 0, engines = 0;
  std::size_t stops = 0;
  double network_km = 0;
};
InstanceStats instance_stats(const Instance& instance);

}  // namespace dartplan::railway
