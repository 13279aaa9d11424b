#include "timed_literals.hpp"

#include <map>

#include "dartplan/core/time_units.hpp"
#include "dartplan/encodings/encoding.hpp"

namespace dartplan::encodings {

std::vector<TimedLiteralEvent> timed_literal_events(const ground::GroundTask& task) {
  std::map<std::int64_t, ground::EffectList> by_time;
  for (const ground::TimedInitialLiteral& til : task.timed_literals) {
    const std::optional<std::int64_t> units = to_units(til.time, Rounding::kNearest);
    if (!units || !on_unit_grid(til.time)) {
      throw UnsupportedTask("a timed initial literal at " + til.time.to_decimal(6) +
                            " is finer than the plan resolution (0.001)");
    }
    ground::EffectList& effects = by_time[*units];
    (til.literal.positive ? effects.adds : effects.deletes).push_back(til.literal.atom);
  }
  std::vector<TimedLiteralEvent> events;
  for (auto& [time, effects] : by_time) {
    std::vector<ground::AtomTouch> touches;
    auto touch = [&](ground::AtomId atom, std::uint8_t role) {
      for (ground::AtomTouch& t : touches) {
        if (t.atom == atom) {
          t.roles |= role;
          return;
        }
      }
      touches.push_back({atom, role});
    };
    for (const ground::AtomId a : effects.adds) touch(a, ground::kAdd);
    for (const ground::AtomId a : effects.deletes) touch(a, ground::kDelete);
    events.push_back({time, std::move(effects), std::move(touches)});
  }
  return events;
}

}  // namespace dartplan::encodings
