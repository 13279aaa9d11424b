#include "dartplan/railway/generator.hpp"

#include <algorithm>
#include <stdexcept>

#include "network.hpp"
#include "dartplan/railway/random.hpp"

namespace dartplan::railway {

namespace {

Gauges sample_branch_gauge(Random& rng) {
  const std::int64_t r = rng.between(0, 2);
  return r == 0 ? kBroad : r == 1 ? kMeter : kDual;
}

// A passing loop over corridor[i] .. corridor[i + 2]: a siding point beside corridor[i + 1],
// with a turnout at corridor[i] and, if `turnouts` is 2, at corridor[i + 2] too.
void add_loop(Instance& instance, Random& rng, const std::vector<std::uint32_t>& corridor, std::size_t i, int turnouts,
              Gauges gauges) {
  const std::uint32_t siding = add_point(instance);
  add_segment(instance, corridor[i], siding, sample_length(rng), gauges, /*connected=*/false);
  add_segment(instance, siding, corridor[i + 2], sample_length(rng), gauges, /*connected=*/turnouts < 2);
  instance.junctions.push_back({corridor[i], corridor[i + 1], siding});
  if (turnouts == 2) instance.junctions.push_back({corridor[i + 2], corridor[i + 1], siding});
}

}  // namespace

Instance generate_nominal(const NominalParams& params) {
  if (params.trains == 0 || params.stations < 2) throw std::invalid_argument("need at least one train and two stations");
  Random rng(params.seed);
  Instance instance;
  instance.name = "nominal-" + std::to_string(params.seed);

  // Which stations the trains run between: distinct, each train its own origin and
  // destination platform there.
  struct Run {
    std::size_t from, to;
    Gauges gauge;
  };
  std::vector<Run> runs;
  std::vector<std::size_t> platforms_needed(params.stations, 0);
  for (std::size_t t = 0; t < params.trains; ++t) {
    const std::size_t from = rng.index(params.stations);
    std::size_t to = rng.index(params.stations - 1);
    if (to >= from) ++to;
    runs.push_back({from, to, sample_train_gauge(rng)});
    ++platforms_needed[from];
    ++platforms_needed[to];
  }
  std::size_t platforms = 0;
  for (std::size_t& n : platforms_needed) platforms += std::max<std::size_t>(n, 1);  // a station without trains has one
  const std::size_t loops = (params.junctions + 1) / 2;
  if (params.points < platforms + loops + std::max<std::size_t>(params.stations, 3 * loops + 1)) {
    throw std::invalid_argument("too few track points for these trains, stations and junctions");
  }
  const std::size_t corridor_points = params.points - platforms - loops;

  // The dual-gauge corridor, "up" from its first point to its last.
  std::vector<std::uint32_t> corridor;
  for (std::size_t i = 0; i < corridor_points; ++i) {
    corridor.push_back(add_point(instance));
    if (i > 0) add_segment(instance, corridor[i - 1], corridor[i], sample_length(rng), kDual);
  }
  // Passing loops on disjoint stretches of three corridor points.
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i + 2 < corridor_points; ++i) starts.push_back(i);
  rng.shuffle(starts);
  std::vector<bool> used(corridor_points, false);
  std::vector<std::size_t> chosen;
  for (const std::size_t i : starts) {
    if (chosen.size() == loops) break;
    if (used[i] || used[i + 1] || used[i + 2]) continue;
    used[i] = used[i + 1] = used[i + 2] = true;
    chosen.push_back(i);
  }
  if (chosen.size() < loops) throw std::invalid_argument("the corridor is too short for these junctions");
  std::sort(chosen.begin(), chosen.end());
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const int turnouts = 2 * (k + 1) <= params.junctions ? 2 : 1;
    add_loop(instance, rng, corridor, chosen[k], turnouts, sample_branch_gauge(rng));
  }

  // Stations at distinct corridor points.
  std::vector<std::uint32_t> station_at(corridor.begin(), corridor.end());
  rng.shuffle(station_at);
  station_at.resize(params.stations);
  std::vector<std::size_t> corridor_index(instance.points.size(), 0);
  for (std::size_t i = 0; i < corridor.size(); ++i) corridor_index[corridor[i]] = i;
  for (std::size_t s = 0; s < params.stations; ++s) {
    instance.stations.push_back({"s" + std::to_string(s), {}});
    if (platforms_needed[s] == 0) add_platform(instance, s, station_at[s], sample_length(rng), kDual);
  }

  for (std::size_t t = 0; t < runs.size(); ++t) {
    const Run& run = runs[t];
    Train train;
    train.name = "t" + std::to_string(t + 1);
    train.gauge = run.gauge;
    train.speed = sample_train_speed(rng);
    train.going_up = corridor_index[station_at[run.from]] < corridor_index[station_at[run.to]];
    // The origin spur points the train's way, so that a rescue engine approaching along the
    // corridor meets it head-on (drive-engine-to-damaged-up/down-train).
    train.origin = add_platform(instance, run.from, station_at[run.from], sample_length(rng), run.gauge, train.going_up);
    train.destination = add_platform(instance, run.to, station_at[run.to], sample_length(rng), run.gauge);
    train.stops.push_back({static_cast<std::uint32_t>(run.to), train.destination, sample_boarding_time(rng)});
    instance.trains.push_back(std::move(train));
  }
  return instance;
}

Instance generate_route(const RouteParams& params) {
  if (params.loops == 0 || params.trains == 0) throw std::invalid_argument("need at least one loop and one train");
  if (params.stops > params.loops) throw std::invalid_argument("more stops per train than loop stations");
  Random rng(params.seed);
  Instance instance;
  instance.name = "route-" + std::to_string(params.loops) + "x" + std::to_string(params.trains) + "-" +
                  std::to_string(params.seed);
  // West terminal, then per loop: plain points, the west turnout, the main track's point (a
  // platform), the east turnout; the east terminal. The siding runs beside the main point.
  std::vector<std::uint32_t> line{add_point(instance)};
  auto extend = [&](std::int64_t length) {
    const std::uint32_t p = add_point(instance);
    add_segment(instance, line.back(), p, length, kDual);
    line.push_back(p);
    return p;
  };
  struct Loop {
    std::uint32_t main, siding;
  };
  std::vector<Loop> loops;
  for (std::size_t i = 0; i < params.loops; ++i) {
    for (std::size_t k = 0; k < params.segment_points; ++k) extend(sample_length(rng));
    const std::uint32_t west = extend(sample_length(rng));
    const std::uint32_t main = extend(rng.between(30, 60));
    const std::uint32_t east = extend(rng.between(30, 60));
    const std::uint32_t siding = add_point(instance);
    add_segment(instance, west, siding, rng.between(30, 60), kDual, false);
    add_segment(instance, siding, east, rng.between(30, 60), kDual, false);
    instance.junctions.push_back({west, main, siding});
    instance.junctions.push_back({east, main, siding});
    instance.stations.push_back({"s" + std::to_string(i), {main, siding}});
    loops.push_back({main, siding});
  }
  for (std::size_t k = 0; k < params.segment_points; ++k) extend(sample_length(rng));
  const std::uint32_t west_end = line.front();
  const std::uint32_t east_end = extend(sample_length(rng));

  // Depots: each train starts on a spur at its end of the line and ends on one at the other.
  const std::size_t depot = instance.stations.size();
  instance.stations.push_back({"depot-west", {}});
  instance.stations.push_back({"depot-east", {}});
  for (std::size_t t = 0; t < params.trains; ++t) {
    Train train;
    train.name = "t" + std::to_string(t + 1);
    train.gauge = sample_train_gauge(rng);
    train.speed = sample_train_speed(rng);
    train.going_up = t % 2 == 0;  // eastbound
    const std::uint32_t from = train.going_up ? west_end : east_end;
    const std::uint32_t to = train.going_up ? east_end : west_end;
    train.origin = add_platform(instance, depot + (train.going_up ? 0 : 1), from, rng.between(10, 30), train.gauge,
                                train.going_up);
    train.destination = add_platform(instance, depot + (train.going_up ? 1 : 0), to, rng.between(10, 30), train.gauge);
    // Stops at distinct loops, in running order; eastbound trains use the main track, westbound
    // ones the siding, as directional platforms.
    std::vector<std::size_t> at(params.loops);
    for (std::size_t i = 0; i < at.size(); ++i) at[i] = i;
    rng.shuffle(at);
    at.resize(params.stops);
    std::sort(at.begin(), at.end());
    if (!train.going_up) std::reverse(at.begin(), at.end());
    for (const std::size_t i : at) {
      train.stops.push_back({static_cast<std::uint32_t>(i), train.going_up ? loops[i].main : loops[i].siding,
                             sample_boarding_time(rng)});
    }
    instance.trains.push_back(std::move(train));
  }
  return instance;
}

void make_head_on(Instance& instance, bool passable) {
  // Route instances keep their loops' turnouts in order: west then east of each loop.
  const std::size_t loops = instance.junctions.size() / 2;
  if (loops < 2 || instance.trains.size() < 2 || instance.junctions.size() % 2 != 0) {
    throw std::invalid_argument("a head-on meeting needs a route instance with at least 2 loops and 2 trains");
  }
  auto set_spur_gauge = [&](std::uint32_t platform, Gauges gauges) {
    if (const std::optional<std::size_t> spur = spur_of(instance, platform)) instance.segments[*spur].gauges = gauges;
  };
  // Meter trains everywhere else, confined to meter spurs, so that neither broad train can
  // wait in a depot for the other.
  for (std::size_t t = 2; t < instance.trains.size(); ++t) {
    Train& train = instance.trains[t];
    train.gauge = kMeter;
    set_spur_gauge(train.origin, kMeter);
    set_spur_gauge(train.destination, kMeter);
  }
  // t1 (eastbound) stands on the first loop's main track, t2 (westbound) on the last one's;
  // each ends in its depot beyond the other. Their depot origins stay, meter only.
  for (std::size_t t = 0; t < 2; ++t) {
    Train& train = instance.trains[t];
    train.gauge = kBroad;
    set_spur_gauge(train.origin, kMeter);
    set_spur_gauge(train.destination, kBroad);
    train.origin = instance.junctions[train.going_up ? 0 : 2 * (loops - 1)].active;
    train.stops.clear();
  }
  // Every siding meter only, so broad trains pass nowhere; the twin keeps t1's own loop dual,
  // where it can step aside at once.
  const std::size_t open_loop = passable ? 0 : loops;
  for (std::size_t l = 0; l < loops; ++l) {
    const std::uint32_t siding = instance.junctions[2 * l].inactive;
    for (Segment& s : instance.segments) {
      if (s.low == siding || s.high == siding) s.gauges = l == open_loop ? kDual : kMeter;
    }
  }
}

std::vector<SuiteEntry> paper_suite(std::uint64_t seed) {
  struct Range {
    std::size_t lo, hi;
    std::size_t at(std::size_t k) const { return lo + ((hi - lo) * k + 4) / 9; }  // k = 0..9 over the group
  };
  struct Group {
    const char* name;
    Range trains, stations, points, junctions;
    Range blocked_trains, blocked_tracks, engine_failures, slowdowns;
  };
  // The paper's two benchmark tables. A disrupted instance is its nominal twin (p101 of p1, ...)
  // with disruptions: the disrupted table's track points are the nominal ones plus one depot per
  // auxiliary engine, its other network counts the same.
  static const Group nominal[] = {
      {"S1", {3, 12}, {5, 17}, {50, 127}, {2, 7}, {1, 1}, {1, 3}, {1, 1}, {1, 3}},
      {"S2", {14, 23}, {18, 31}, {136, 213}, {8, 13}, {1, 1}, {3, 4}, {1, 1}, {3, 5}},
      {"M1", {25, 35}, {32, 45}, {222, 300}, {14, 20}, {1, 2}, {5, 6}, {1, 1}, {6, 8}},
      {"M2", {35, 45}, {45, 57}, {300, 392}, {20, 29}, {2, 3}, {10, 13}, {2, 3}, {13, 17}},
      {"L1", {46, 56}, {59, 71}, {402, 494}, {30, 39}, {3, 4}, {13, 16}, {3, 3}, {17, 21}},
      {"L2", {58, 68}, {73, 85}, {505, 597}, {40, 49}, {4, 5}, {16, 19}, {3, 4}, {22, 26}},
      {"L3", {69, 80}, {87, 100}, {607, 700}, {50, 60}, {5, 6}, {20, 23}, {4, 5}, {26, 30}},
      {"VL1", {80, 92}, {100, 115}, {700, 793}, {60, 72}, {8, 9}, {30, 34}, {6, 7}, {46, 51}},
      {"VL2", {93, 106}, {117, 132}, {803, 896}, {73, 86}, {9, 10}, {34, 38}, {7, 8}, {52, 57}},
      {"VL3", {107, 120}, {134, 150}, {906, 1000}, {87, 100}, {10, 10}, {38, 42}, {8, 8}, {57, 63}},
  };
  std::vector<SuiteEntry> out;
  for (int kind = 0; kind < 2; ++kind) {
    for (std::size_t g = 0; g < 10; ++g) {
      for (std::size_t k = 0; k < 10; ++k) {
        const Group& group = nominal[g];
        const std::size_t twin = g * 10 + k + 1;  // the nominal instance's number
        SuiteEntry e;
        e.name = "p" + std::to_string(out.size() + 1);
        e.group = group.name;
        e.disrupted = kind == 1;
        e.nominal = {group.trains.at(k), group.stations.at(k), group.points.at(k), group.junctions.at(k),
                     seed * 1000 + twin};
        if (e.disrupted) {
          e.disruptions = {group.blocked_trains.at(k), group.blocked_tracks.at(k), group.slowdowns.at(k),
                           group.engine_failures.at(k)};
        }
        out.push_back(e);
      }
    }
  }
  return out;
}

}  // namespace dartplan::railway
