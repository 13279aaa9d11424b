#pragma once

// The random routes the search and bound tests share: 2-4 loops, 2-5 trains, 1-2 stops, some
// single-gauge loop tracks, every third with disruptions (blocked trains, blocked tracks,
// slowdowns, an engine failure and its rescue), as PDDL for domains/railway/domain.pddl.

#include <cstdint>
#include <string>

#include "dartplan/railway/generator.hpp"
#include "dartplan/railway/pddl_writer.hpp"

namespace dartplan::testing {

inline std::string random_route_problem(std::uint64_t seed) {
  railway::RouteParams params;
  params.loops = 2 + seed % 3;
  params.trains = 2 + (seed / 3) % 4;
  params.stops = 1 + seed % 2;
  params.seed = seed;
  railway::Instance instance = railway::generate_route(params);
  if (seed % 3 == 0) railway::add_disruptions(instance, {1, 1, 2, seed % 2}, seed);
  return railway::write_problem(instance);
}

}  // namespace dartplan::testing
