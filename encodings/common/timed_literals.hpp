#pragma once

// The problem's timed initial literals as the encodings take them: grouped by time, those of one
// time are one event without conditions, as the validator applies them at one instant. Every
// plan has each event once, also after its last action, and the makespan ignores them.

#include <cstdint>
#include <vector>

#include "dartplan/ground/ground_task.hpp"
#include "dartplan/ground/interference.hpp"

namespace dartplan::encodings {

struct TimedLiteralEvent {
  std::int64_t time = 0;  // units
  ground::EffectList effects;
  std::vector<ground::AtomTouch> touches;  // one entry per atom
};

// By time. Throws UnsupportedTask for a time finer than the plan resolution (0.001), which a
// plan's unit times cannot be placed against.
std::vector<TimedLiteralEvent> timed_literal_events(const ground::GroundTask& task);

}  // namespace dartplan::encodings
