#include "dartplan/railway/pddl_writer.hpp"

#include <fmt/format.h>

#include <set>

namespace dartplan::railway {

std::string fixed_text(std::int64_t value, int decimals) {
  std::int64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const bool negative = value < 0;
  const std::int64_t magnitude = negative ? -value : value;
  std::string text = std::to_string(magnitude / scale);
  std::string fraction = fmt::format("{:0{}}", magnitude % scale, decimals);
  while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
  if (!fraction.empty()) text += "." + fraction;
  return negative ? "-" + text : text;
}

std::string write_problem(const Instance& in) {
  std::string out;
  auto line = [&](const std::string& text) { out += "    " + text + "\n"; };
  auto p = [&](std::uint32_t point) -> const std::string& { return in.points[point]; };

  out += "(define (problem " + in.name + ")\n  (:domain railway)\n  (:objects\n";
  std::string names;
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    names += (i % 20 == 0 ? (i == 0 ? "" : " - track-point\n    ") : " ") + in.points[i];
  }
  line(names + " - track-point");
  names.clear();
  for (const Train& t : in.trains) names += t.name + " ";
  line(names + "- train");
  if (!in.engines.empty()) {
    names.clear();
    for (const Engine& e : in.engines) names += e.name + " ";
    line(names + "- engine");
  }
  names.clear();
  for (const Station& s : in.stations) names += s.name + " ";
  line(names + "- station");
  line("broad meter - gauge-type)");
  out += "  (:init\n";

  line(";; network: routing, accessibility, gauges, orientation, distances (km), slowdowns");
  std::set<std::uint32_t> occupied;
  for (const Train& t : in.trains) occupied.insert(t.origin);
  for (const Engine& e : in.engines) occupied.insert(e.at);
  for (const Segment& s : in.segments) {
    const std::string a = p(s.low), b = p(s.high);
    const char* routing = s.connected ? "connected" : "not-connected";
    line(fmt::format("({} {} {}) ({} {} {}) (track-accessible {} {}) (track-accessible {} {})", routing, a, b, routing, b, a,
                     a, b, b, a));
    for (const Gauges g : {kBroad, kMeter}) {
      if ((s.gauges & g) != 0) line(fmt::format("(track-gauge {} {} {}) (track-gauge {} {} {})", a, b, gauge_name(g), b, a, gauge_name(g)));
    }
    if (s.blocked) {
      line(fmt::format("(track-blocked {} {}) (track-blocked {} {})", a, b, b, a));
      if (s.clear_time) {
        const std::string minutes = fixed_text(*s.clear_time, 1);
        line(fmt::format("(= (track-clear-time {} {}) {}) (= (track-clear-time {} {}) {})", a, b, minutes, b, a, minutes));
      }
    } else {
      line(fmt::format("(track-clear {} {}) (track-clear {} {})", a, b, b, a));
    }
    const std::string km = fixed_text(s.length, 1), slow = fixed_text(s.slowdown, 3);
    line(fmt::format("(upward {} {}) (downward {} {}) (= (distance {} {}) {}) (= (distance {} {}) {})", a, b, b, a, a, b, km,
                     b, a, km));
    line(fmt::format("(= (slowdown {} {}) {}) (= (slowdown {} {}) {})", a, b, slow, b, a, slow));
  }
  for (const Junction& j : in.junctions) {
    line(fmt::format("(junction-point {}) (turnout-alternatives {} {} {}) (turnout-alternatives {} {} {})", p(j.point),
                     p(j.point), p(j.active), p(j.inactive), p(j.point), p(j.inactive), p(j.active)));
  }
  std::string free;
  for (std::uint32_t i = 0; i < in.points.size(); ++i) {
    if (occupied.count(i) == 0) free += "(free " + p(i) + ") ";
  }
  line(free);
  line(fmt::format("(= (turnout-time) {})", fixed_text(in.turnout_time, 1)));

  line(";; stations");
  for (const Station& s : in.stations) {
    std::string platforms;
    for (const std::uint32_t q : s.platforms) platforms += "(platform-at " + p(q) + " " + s.name + ") ";
    if (!platforms.empty()) line(platforms);
  }

  line(";; trains");
  for (const Train& t : in.trains) {
    const char* gauge = gauge_name(t.gauge);
    line(fmt::format("(train-at {} {}) (train-gauge {} {}) ({} {}) (= (train-speed {}) {})", t.name, p(t.origin), t.name,
                     gauge, t.going_up ? "train-going-up" : "train-going-down", t.name, t.name, fixed_text(t.speed, 3)));
    std::set<std::uint32_t> on_gauge;
    for (const Segment& s : in.segments) {
      if ((s.gauges & t.gauge) == 0) continue;
      on_gauge.insert(s.low);
      on_gauge.insert(s.high);
    }
    std::string facts;
    for (const std::uint32_t q : on_gauge) {
      if (!(q == t.origin && t.blockage_time)) facts += "(train-not-blocked " + t.name + " " + p(q) + ") ";
      if (!(q == t.origin && t.engine_failed)) facts += "(engine-not-damaged " + t.name + " " + p(q) + ") ";
    }
    line(facts);
    if (t.blockage_time) {
      line(fmt::format("(train-blocked {} {}) (= (train-blockage-time {} {}) {})", t.name, p(t.origin), t.name, p(t.origin),
                       fixed_text(*t.blockage_time, 1)));
    }
    if (t.engine_failed) line(fmt::format("(engine-damaged {} {})", t.name, p(t.origin)));
    std::set<std::uint32_t> stations;
    for (const Stop& stop : t.stops) {
      line(fmt::format("(boarding-point {} {})", t.name, p(stop.platform)));
      if (stations.insert(stop.station).second) {
        line(fmt::format("(= (boarding-time {} {}) {})", t.name, in.stations[stop.station].name,
                         fixed_text(stop.boarding_time, 1)));
      }
    }
  }
  if (!in.engines.empty()) line(";; auxiliary engines");
  for (const Engine& e : in.engines) {
    line(fmt::format("(engine-at {} {}) (engine-free {}) (engine-gauge {} {}) ({} {}) (= (engine-speed {}) {})", e.name,
                     p(e.at), e.name, e.name, gauge_name(e.gauge), e.going_up ? "engine-going-up" : "engine-going-down",
                     e.name, e.name, fixed_text(e.speed, 3)));
    line(fmt::format("(= (engine-attach-time {}) {})", e.name, fixed_text(e.attach_time, 1)));
  }
  out += "  )\n  (:goal (and\n";
  for (const Train& t : in.trains) {
    std::string goal = "(train-at " + t.name + " " + p(t.destination) + ")";
    for (const Stop& stop : t.stops) goal += " (passengers-boarded " + t.name + " " + p(stop.platform) + ")";
    line(goal);
  }
  out += "  ))\n  (:metric minimize (total-time)))\n";
  return out;
}

}  // namespace dartplan::railway
