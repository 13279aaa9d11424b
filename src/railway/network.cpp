#include "network.hpp"

#include <deque>

namespace dartplan::railway {

const char* gauge_name(Gauges single) { return single == kMeter ? "meter" : "broad"; }

std::uint32_t add_point(Instance& instance) {
  const auto id = static_cast<std::uint32_t>(instance.points.size());
  instance.points.push_back("p" + std::to_string(id));
  return id;
}

std::size_t add_segment(Instance& instance, std::uint32_t low, std::uint32_t high, std::int64_t length, Gauges gauges,
                        bool connected) {
  Segment s;
  s.low = low;
  s.high = high;
  s.length = length;
  s.gauges = gauges;
  s.connected = connected;
  instance.segments.push_back(s);
  return instance.segments.size() - 1;
}

std::uint32_t add_platform(Instance& instance, std::size_t station, std::uint32_t at, std::int64_t length, Gauges gauges,
                           bool upward_into_platform) {
  const std::uint32_t platform = add_point(instance);
  if (upward_into_platform) {
    add_segment(instance, at, platform, length, gauges);
  } else {
    add_segment(instance, platform, at, length, gauges);
  }
  instance.stations[station].platforms.push_back(platform);
  return platform;
}

bool route_exists(const Instance& instance, std::uint32_t from, std::uint32_t to, Gauges gauge, bool avoid_blocked,
                  const std::vector<bool>& closed) {
  std::vector<std::vector<std::uint32_t>> next(instance.points.size());
  for (std::size_t i = 0; i < instance.segments.size(); ++i) {
    const Segment& s = instance.segments[i];
    if ((s.gauges & gauge) == 0 || (!closed.empty() && closed[i])) continue;
    if (s.blocked && (avoid_blocked || !s.clear_time)) continue;
    next[s.low].push_back(s.high);
    next[s.high].push_back(s.low);
  }
  std::vector<bool> seen(instance.points.size(), false);
  std::deque<std::uint32_t> queue{from};
  seen[from] = true;
  while (!queue.empty()) {
    const std::uint32_t p = queue.front();
    queue.pop_front();
    if (p == to) return true;
    for (const std::uint32_t q : next[p]) {
      if (!seen[q]) {
        seen[q] = true;
        queue.push_back(q);
      }
    }
  }
  return false;
}

InstanceStats instance_stats(const Instance& instance) {
  InstanceStats s;
  s.trains = instance.trains.size();
  s.stations = instance.stations.size();
  s.points = instance.points.size();
  s.junctions = instance.junctions.size();
  s.segments = instance.segments.size();
  s.engines = instance.engines.size();
  for (const Train& t : instance.trains) {
    s.blocked_trains += t.blockage_time ? 1 : 0;
    s.engine_failures += t.engine_failed ? 1 : 0;
    s.stops += t.stops.size();
  }
  for (const Segment& seg : instance.segments) {
    s.blocked_tracks += seg.blocked ? 1 : 0;
    s.slowdowns += seg.slowdown > 0 ? 1 : 0;
    s.network_km += static_cast<double>(seg.length) / 10.0;
  }
  return s;
}

std::optional<std::size_t> spur_of(const Instance& instance, std::uint32_t platform) {
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < instance.segments.size(); ++i) {
    const Segment& s = instance.segments[i];
    if (s.low != platform && s.high != platform) continue;
    if (found) return std::nullopt;  // not a spur
    found = i;
  }
  return found;
}

}  // namespace dartplan::railway
