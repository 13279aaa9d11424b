#pragma once

// The DART benchmark generator (the paper's GenerateNominal and GenerateDisrupted, with its
// parameter table) and a route mode the paper lacks. Deterministic by seed on every platform:
// all sampling is integer arithmetic on a fixed PRNG (random.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "dartplan/railway/instance.hpp"

namespace dartplan::railway {

struct NominalParams {
  std::size_t trains = 3;
  std::size_t stations = 5;
  std::size_t points = 50;  // all track points: corridor, platforms, loop branches, depots
  std::size_t junctions = 2;  // turnouts; each passing loop has two
  std::uint64_t seed = 1;
};

struct DisruptionParams {
  std::size_t blocked_trains = 0;
  std::size_t blocked_tracks = 0;
  std::size_t slowdowns = 0;
  std::size_t engine_failures = 0;  // each gets its own rescue engine
};

// Which way a deliberately infeasible instance fails.
enum class Infeasibility {
  kNone,
  kCutRoute,      // a blocked segment without a clearing time on a train's only route
  kWrongGaugeRescue,  // a failed engine whose rescue engine has the other gauge
};

// A corridor of dual-gauge track, stations on spurs of their trains' gauges, passing loops
// (two turnouts each) giving parallel routes, trains from their origin platform to a
// destination platform of another station, where they board. Every train can run alone, one
// after another, whatever the others do: origins and destinations are platforms only that
// train uses.
Instance generate_nominal(const NominalParams& params);

// Adds disruptions to a nominal instance (seeded by `seed`): blocked trains at their origins,
// blocked segments that leave every train (and rescue) a route around them, slowdowns on
// unblocked segments, engine failures at trains' origins each with a rescue engine of the
// train's gauge in a depot, approaching head-on.
void add_disruptions(Instance& instance, const DisruptionParams& params, std::uint64_t seed);

struct RouteParams {
  std::size_t loops = 6;          // passing loops along the line, a station at each
  std::size_t trains = 6;         // alternately eastbound and westbound
  std::size_t stops = 2;          // boarding stations per train, between its ends
  std::size_t segment_points = 1;  // plain points between consecutive loops (route length)
  std::uint64_t seed = 1;
};

// A single-track line through passing loops; trains enter from depots at both ends, stop at
// several loop stations and end in the depot at the far end: they must meet and pass.
Instance generate_route(const RouteParams& params);

// Two broad-gauge trains facing each other on the line of a route instance (t1 on the first
// loop's main track heading east, t2 on the last one's heading west, each bound for its depot
// beyond the other), every other train meter gauge in meter-only depots, every siding meter
// only: no plan, though each train alone can reach its goal. With `passable`, the first
// loop's siding is dual gauge (t1 steps aside there) and the instance has a plan. Throws std::invalid_argument
// unless `instance` came from generate_route with at least 2 loops and 2 trains.
void make_head_on(Instance& instance, bool passable);

// Why the instance has no plan, or "" if every train has a gauge-compatible route to each stop
// and its destination avoiding uncleared blockages, and every failed engine a rescue.
std::string feasibility_problem(const Instance& instance);

// Makes a solvable instance unsolvable in the given way (seeded); throws std::invalid_argument
// if the instance offers no place to do it.
void make_infeasible(Instance& instance, Infeasibility how, std::uint64_t seed);

// The paper's 200-instance suite: the counts of its two benchmark tables for instance pN. The
// disrupted p(100 + k) is the nominal pk (same counts and seed) with disruptions added.
struct SuiteEntry {
  std::string name;   // "p1".."p200"
  std::string group;  // "S1".."VL3"
  bool disrupted = false;
  NominalParams nominal;
  DisruptionParams disruptions;
};
std::vector<SuiteEntry> paper_suite(std::uint64_t seed);

}  // namespace dartplan::railway
