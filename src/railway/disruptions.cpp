#include <algorithm>
#include <stdexcept>

#include "dartplan/railway/generator.hpp"
#include "network.hpp"
#include "dartplan/railway/random.hpp"

namespace dartplan::railway {

namespace {

// Why this train cannot reach its stops and destination, or "".
std::string train_problem(const Instance& instance, const Train& train, bool avoid_blocked, const std::vector<bool>& closed) {
  const Gauges gauge = train.gauge;
  std::uint32_t at = train.origin;
  if (train.engine_failed) {
    // Some engine of the train's gauge, heading the other way, reaches the point beside the
    // train and drives onto it in the train's direction of travel.
    const std::optional<std::size_t> spur = spur_of(instance, train.origin);
    bool rescued = false;
    for (const Engine& e : instance.engines) {
      if (e.gauge != gauge || e.going_up == train.going_up || !spur) continue;
      const Segment& s = instance.segments[*spur];
      const bool head_on = train.going_up ? s.high == train.origin : s.low == train.origin;
      const std::uint32_t beside = s.low == train.origin ? s.high : s.low;
      if (head_on && (s.gauges & gauge) != 0 && route_exists(instance, e.at, beside, e.gauge, avoid_blocked, closed)) {
        rescued = true;
        break;
      }
    }
    if (!rescued) return train.name + "'s failed engine has no rescue engine of its gauge that can reach it head-on";
  }
  for (const Stop& stop : train.stops) {
    if (!route_exists(instance, at, stop.platform, gauge, avoid_blocked, closed)) {
      return train.name + " has no " + gauge_name(gauge) + "-gauge route from " + instance.points[at] + " to " +
             instance.points[stop.platform];
    }
    at = stop.platform;
  }
  if (!route_exists(instance, at, train.destination, gauge, avoid_blocked, closed)) {
    return train.name + " has no " + gauge_name(gauge) + "-gauge route to its destination " + instance.points[train.destination];
  }
  return "";
}

std::string routes_problem(const Instance& instance, bool avoid_blocked, const std::vector<bool>& closed = {}) {
  for (const Train& t : instance.trains) {
    if (std::string problem = train_problem(instance, t, avoid_blocked, closed); !problem.empty()) return problem;
  }
  return "";
}

// Points on the line that every gauge can leave: more than one segment (not a platform or a
// depot), one of them dual-gauge.
std::vector<std::size_t> line_points(const Instance& instance) {
  std::vector<std::size_t> degree(instance.points.size(), 0);
  std::vector<bool> dual(instance.points.size(), false);
  for (const Segment& s : instance.segments) {
    ++degree[s.low];
    ++degree[s.high];
    if (s.gauges == kDual) dual[s.low] = dual[s.high] = true;
  }
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < degree.size(); ++p) {
    if (degree[p] > 1 && dual[p]) out.push_back(p);
  }
  return out;
}

// A depot spur for a rescue engine of `train`, somewhere along the line.
void add_rescue_engine(Instance& instance, Random& rng, const Train& train, Gauges gauge) {
  const std::vector<std::size_t> line = line_points(instance);
  const auto at = static_cast<std::uint32_t>(line[rng.index(line.size())]);
  const std::uint32_t depot = add_point(instance);
  add_segment(instance, at, depot, sample_length(rng), gauge);
  Engine e;
  e.name = "e" + std::to_string(instance.engines.size() + 1);
  e.gauge = gauge;
  e.speed = kEngineSpeed;
  e.at = depot;
  e.going_up = !train.going_up;
  e.attach_time = sample_attach_time(rng);
  instance.engines.push_back(e);
}

}  // namespace

std::string feasibility_problem(const Instance& instance) {
  for (std::size_t i = 0; i < instance.trains.size(); ++i) {
    for (std::size_t j = i + 1; j < instance.trains.size(); ++j) {
      const Train& a = instance.trains[i];
      const Train& b = instance.trains[j];
      if (a.origin == b.origin || a.destination == b.destination || a.origin == b.destination ||
          a.destination == b.origin) {
        return a.name + " and " + b.name + " share an origin or destination platform";
      }
    }
  }
  return routes_problem(instance, /*avoid_blocked=*/false);
}

void add_disruptions(Instance& instance, const DisruptionParams& params, std::uint64_t seed) {
  Random rng(seed);
  if (params.blocked_trains + params.engine_failures > instance.trains.size()) {
    throw std::invalid_argument("more blocked trains and engine failures than trains");
  }
  std::vector<std::size_t> order(instance.trains.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  rng.shuffle(order);
  std::size_t next = 0;
  for (std::size_t k = 0; k < params.blocked_trains; ++k) instance.trains[order[next++]].blockage_time = sample_blockage_time(rng);
  for (std::size_t k = 0; k < params.engine_failures; ++k) {
    Train& train = instance.trains[order[next++]];
    train.engine_failed = true;
    add_rescue_engine(instance, rng, train, train.gauge);
  }

  // Blocked segments that leave every train and rescue a route around them all.
  std::vector<std::size_t> segments(instance.segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) segments[i] = i;
  rng.shuffle(segments);
  std::size_t blocked = 0;
  for (const std::size_t i : segments) {
    if (blocked == params.blocked_tracks) break;
    instance.segments[i].blocked = true;
    if (!routes_problem(instance, /*avoid_blocked=*/true).empty()) {
      instance.segments[i].blocked = false;
      continue;
    }
    instance.segments[i].clear_time = sample_clear_time(rng);
    ++blocked;
  }
  if (blocked < params.blocked_tracks) {
    throw std::invalid_argument("only " + std::to_string(blocked) + " segments can be blocked without cutting a route");
  }
  std::vector<std::size_t> open;
  for (const std::size_t i : segments) {
    if (!instance.segments[i].blocked) open.push_back(i);
  }
  if (params.slowdowns > open.size()) throw std::invalid_argument("more slowdowns than unblocked segments");
  for (std::size_t k = 0; k < params.slowdowns; ++k) instance.segments[open[k]].slowdown = sample_slowdown(rng);
}

void make_infeasible(Instance& instance, Infeasibility how, std::uint64_t seed) {
  Random rng(seed);
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < instance.trains.size(); ++i) {
    if (!instance.trains[i].engine_failed && spur_of(instance, instance.trains[i].origin)) candidates.push_back(i);
  }
  if (candidates.empty()) throw std::invalid_argument("no train to make the instance infeasible with");
  Train& train = instance.trains[candidates[rng.index(candidates.size())]];
  switch (how) {
    case Infeasibility::kNone: return;
    case Infeasibility::kCutRoute: {
      // The train's origin spur is its only way out: blocked, and nobody can clear it.
      Segment& s = instance.segments[*spur_of(instance, train.origin)];
      s.blocked = true;
      s.clear_time.reset();
      s.slowdown = 0;
      return;
    }
    case Infeasibility::kWrongGaugeRescue:
      train.engine_failed = true;
      add_rescue_engine(instance, rng, train, train.gauge == kBroad ? kMeter : kBroad);
      return;
  }
}

}  // namespace dartplan::railway
