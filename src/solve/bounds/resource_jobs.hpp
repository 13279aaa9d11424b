#pragma once

// What every plan must do on each unary resource (lower_bound.hpp's one-machine bound): the jobs
// of the objects whose every way to their goal position holds it, and of the goal atoms only
// its holders add. The one-machine bound reads one resource at a time; the job-shop bound reads
// them together, with each object's jobs in the order its ways impose.

#include <cstdint>
#include <optional>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/unary_resources.hpp"
#include "dartplan/solve/lower_bound.hpp"
#include "object_positions.hpp"

namespace dartplan::solve {

// One object's use of a resource that every plan needs: Jackson's release, processing and tail.
struct ResourceJob {
  std::optional<std::uint32_t> target;  // the object's, in JobTable::targets; none for a goal atom's
  std::vector<ground::ActionId> holders;  // each once
  std::int64_t release = kNever;
  std::int64_t processing = kNever;
  std::int64_t tail = kNever;
};

// A resource with two jobs or more, no holder of which serves two of them.
struct Machine {
  std::uint32_t resource;  // in JobTable::resources
  std::vector<ResourceJob> jobs;
};

struct JobTable {
  std::vector<PositionTarget> targets;
  std::vector<ground::UnaryResource> resources;
  std::vector<Machine> machines;
  bool complete = false;  // false where the budget ran out (the machines so far)
};

// `earliest`: the h-max or h² times of the happenings; `budget`: inner steps.
JobTable resource_jobs(const ground::GroundTask& task, const IdVector<ground::HappeningId, std::int64_t>& earliest,
                       std::int64_t epsilon_units, std::uint64_t budget);

}  // namespace dartplan::solve
