#include "timed_group_search.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace dartplan::solve::search {

using ground::ActionId;
using ground::AtomId;

namespace {

// The atom must be written to `value` at a time ≤ `deadline`: a placed happening needs it.
using Obligation = Debt;

// The search's own path, as the timeline's sink: what its placed executions write, need and
// touch, by atom.
class PathOverlay {
 public:
  struct Lists {
    std::vector<AtomWrite> writes;
    std::vector<AtomNeed> needs;
    std::vector<AtomTouchAt> touches;
  };

  void add_execution(ActionId id, std::int64_t start, std::int64_t end) {
    executions_[id.index()].emplace_back(start, end);
    journal_.push_back({Entry::kExecution, id.index()});
  }
  void add_need(AtomId atom, AtomNeed need) {
    by_atom_[atom.index()].needs.push_back(need);
    journal_.push_back({Entry::kNeed, atom.index()});
  }
  void add_write(AtomId atom, AtomWrite write) {
    std::vector<AtomWrite>& writes = by_atom_[atom.index()].writes;
    if (writes.empty()) written_.push_back(atom);
    writes.push_back(write);
    Entry entry{Entry::kWrite, atom.index()};
    // The atom's last write (the first of the latest time) as it was, for the rollback.
    const auto at = std::lower_bound(last_writes_.begin(), last_writes_.end(), atom,
                                     [](const std::pair<AtomId, AtomWrite>& w, AtomId a) { return w.first < a; });
    if (at == last_writes_.end() || at->first != atom) {
      last_writes_.insert(at, {atom, write});
    } else if (write.time > at->second.time) {
      entry.replaced = at->second;
      at->second = write;
    }
    journal_.push_back(entry);
  }
  void add_touch(AtomId atom, AtomTouchAt touch) {
    by_atom_[atom.index()].touches.push_back(touch);
    journal_.push_back({Entry::kTouch, atom.index()});
  }
  // Empty again, keeping its storage: one overlay serves every node a search expands.
  void clear() {
    for (auto& [atom, lists] : by_atom_) {
      lists.writes.clear();
      lists.needs.clear();
      lists.touches.clear();
    }
    for (auto& [action, list] : executions_) list.clear();
    journal_.clear();
    written_.clear();
    last_writes_.clear();
  }
  // Everything added since `mark()` taken away again: a child's action tried on its parent's
  // path without building the path's overlay anew.
  std::size_t mark() const { return journal_.size(); }
  void rollback(std::size_t mark) {
    for (; journal_.size() > mark; journal_.pop_back()) {
      const Entry& e = journal_.back();
      switch (e.kind) {
        case Entry::kExecution: executions_[e.key].pop_back(); break;
        case Entry::kNeed: by_atom_[e.key].needs.pop_back(); break;
        case Entry::kWrite: {
          std::vector<AtomWrite>& writes = by_atom_[e.key].writes;
          writes.pop_back();
          if (writes.empty()) written_.pop_back();  // the last atom written first (journal order)
          const AtomId atom{e.key};
          const auto at = std::lower_bound(last_writes_.begin(), last_writes_.end(), atom,
                                           [](const std::pair<AtomId, AtomWrite>& w, AtomId a) { return w.first < a; });
          if (writes.empty()) {
            last_writes_.erase(at);
          } else if (e.replaced) {
            at->second = *e.replaced;
          }
          break;
        }
        case Entry::kTouch: by_atom_[e.key].touches.pop_back(); break;
      }
    }
  }

  const Lists* lists(AtomId atom) const {
    const auto it = by_atom_.find(atom.index());
    return it == by_atom_.end() ? nullptr : &it->second;
  }
  const std::vector<std::pair<std::int64_t, std::int64_t>>* executions(ActionId id) const {
    const auto it = executions_.find(id.index());
    return it == executions_.end() ? nullptr : &it->second;
  }
  // The atoms the path writes, with its last write of each (the first of the latest time), by
  // atom. Kept along the writes and rollbacks: every child's key and its heuristic's state read
  // it, and building it from the writes was a seventh of the weave on paths of 400 actions.
  const std::vector<std::pair<AtomId, AtomWrite>>& last_writes() const { return last_writes_; }
  // The atoms the path makes true at some time from x on (a match lit, to burn out later).
  std::vector<AtomId> true_from(std::int64_t x) const {
    std::vector<AtomId> out;
    for (const AtomId atom : written_) {
      const std::vector<AtomWrite>& writes = by_atom_.at(atom.index()).writes;
      if (std::any_of(writes.begin(), writes.end(), [&](const AtomWrite& w) { return w.value && w.time >= x; })) out.push_back(atom);
    }
    return out;
  }
  // The atoms the path writes, with the value of its last write.
  std::vector<std::pair<AtomId, bool>> own_state() const {
    std::vector<std::pair<AtomId, bool>> out;
    for (const auto& [atom, write] : last_writes()) out.emplace_back(atom, write.value);
    return out;
  }

 private:
  struct Entry {
    enum Kind : std::uint8_t { kExecution, kNeed, kWrite, kTouch } kind;
    std::size_t key;  // the action's or the atom's index
    std::optional<AtomWrite> replaced = std::nullopt;  // a write's: the last write it took over from
  };
  std::unordered_map<std::size_t, Lists> by_atom_;
  std::unordered_map<std::size_t, std::vector<std::pair<std::int64_t, std::int64_t>>> executions_;
  std::vector<Entry> journal_;
  std::vector<AtomId> written_;  // the atoms with writes, in the order of their first
  std::vector<std::pair<AtomId, AtomWrite>> last_writes_;  // by atom
};

// The timeline and the path together.
class View {
 public:
  View(const Timeline& base, const PathOverlay& path) : base_(base), path_(path) {}

  bool value(AtomId atom, std::int64_t x) const {
    std::optional<AtomWrite> latest;
    const std::vector<AtomWrite>& writes = base_.writes(atom);
    const auto after = std::upper_bound(writes.begin(), writes.end(), x, [](std::int64_t t, const AtomWrite& w) { return t < w.time; });
    if (after != writes.begin()) latest = *std::prev(after);
    if (const PathOverlay::Lists* own = path_.lists(atom)) {
      for (const AtomWrite& w : own->writes) {
        if (w.time <= x && (!latest || w.time >= latest->time)) latest = w;
      }
    }
    return latest ? latest->value : base_.initially(atom);
  }
  // The earliest write of the atom after time x; kForever + 1 if none.
  std::int64_t next_write_after(AtomId atom, std::int64_t x) const {
    std::int64_t next = kForever + 1;
    const std::vector<AtomWrite>& writes = base_.writes(atom);
    const auto after = std::upper_bound(writes.begin(), writes.end(), x, [](std::int64_t t, const AtomWrite& w) { return t < w.time; });
    if (after != writes.end()) next = after->time;
    if (const PathOverlay::Lists* own = path_.lists(atom)) {
      for (const AtomWrite& w : own->writes) {
        if (w.time > x) next = std::min(next, w.time);
      }
    }
    return next;
  }
  // The latest write in [from, to] that sets the atom other than `value`, if any.
  std::optional<std::int64_t> written_otherwise(AtomId atom, std::int64_t from, std::int64_t to, bool value) const {
    std::optional<std::int64_t> latest;
    if (from > to) return latest;
    const std::vector<AtomWrite>& writes = base_.writes(atom);
    auto it = std::lower_bound(writes.begin(), writes.end(), from, [](const AtomWrite& w, std::int64_t t) { return w.time < t; });
    for (; it != writes.end() && it->time <= to; ++it) {
      if (it->value != value) latest = it->time;
    }
    if (const PathOverlay::Lists* own = path_.lists(atom)) {
      for (const AtomWrite& w : own->writes) {
        if (w.time >= from && w.time <= to && w.value != value) latest = std::max(latest.value_or(w.time), w.time);
      }
    }
    return latest;
  }
  template <class Visit>
  void for_each_need(AtomId atom, Visit visit) const {
    for (const AtomNeed& n : base_.needs(atom)) visit(n);
    if (const PathOverlay::Lists* own = path_.lists(atom)) {
      for (const AtomNeed& n : own->needs) visit(n);
    }
  }
  // The latest touch of the atom less than ε from `at` that interferes with `roles`, if any.
  std::optional<std::int64_t> interference_near(AtomId atom, std::int64_t at, std::uint8_t roles) const {
    const std::int64_t eps = base_.epsilon();
    std::optional<std::int64_t> latest;
    const std::vector<AtomTouchAt>& touches = base_.touches(atom);
    auto it = std::lower_bound(touches.begin(), touches.end(), at - eps + 1,
                               [](const AtomTouchAt& t, std::int64_t x) { return t.time < x; });
    for (; it != touches.end() && it->time < at + eps; ++it) {
      if (ground::touches_interfere(roles, it->roles)) latest = it->time;
    }
    if (const PathOverlay::Lists* own = path_.lists(atom)) {
      for (const AtomTouchAt& t : own->touches) {
        if (t.time > at - eps && t.time < at + eps && ground::touches_interfere(roles, t.roles)) {
          latest = std::max(latest.value_or(t.time), t.time);
        }
      }
    }
    return latest;
  }
  // The latest end of an execution of the action, placed or on the path, that [start, end]
  // would overlap or come within ε of, if any.
  std::optional<std::int64_t> overlapped_execution_end(ActionId id, std::int64_t start, std::int64_t end) const {
    const std::int64_t eps = base_.epsilon();
    std::optional<std::int64_t> latest;
    auto visit = [&](const std::pair<std::int64_t, std::int64_t>& other) {
      if (start >= other.second + eps || end + eps <= other.first) return;
      latest = std::max(latest.value_or(other.second), other.second);
    };
    std::for_each(base_.executions(id).begin(), base_.executions(id).end(), visit);
    if (const auto* own = path_.executions(id)) std::for_each(own->begin(), own->end(), visit);
    return latest;
  }
  // The path's own times at which whether an action fits may change on the atom (its writes
  // and touches; the timeline's are in Timeline::event_times).
  void own_event_times(AtomId atom, std::vector<std::int64_t>& out) const {
    if (const PathOverlay::Lists* own = path_.lists(atom)) {
      for (const AtomWrite& w : own->writes) out.push_back(w.time);
      for (const AtomTouchAt& t : own->touches) out.push_back(t.time);
    }
  }

  const Timeline& base() const { return base_; }

 private:
  const Timeline& base_;
  const PathOverlay& path_;
};

// Whether the action fits at one start: the obligations after it if so; if not, the earliest
// later start at which the reason found may be gone (safe-interval planning's interval end: the
// opposing train's touch plus ε, the next write of a condition's atom), kNever where no later
// start can fit.
struct Tried {
  static constexpr std::int64_t kNever = kForever;
  std::optional<std::vector<Obligation>> obligations;
  std::int64_t retry = 0;
};

Tried fits(const View& view, ActionId id, std::int64_t start, const std::vector<Obligation>& obligations) {
  const Timeline& base = view.base();
  const ActionShape& shape = base.shape(id);
  const ground::GroundAction& action = base.task().action(id);
  const std::int64_t end = start + shape.duration;
  const std::int64_t eps = base.epsilon();
  auto retry_at = [&](std::int64_t at) { return Tried{std::nullopt, std::max(at, start + 1)}; };
  // Clashes last while the start stays below these times, whatever else happens.
  if (const auto other_end = view.overlapped_execution_end(id, start, end)) return retry_at(*other_end + eps);
  // ε-separation from every interfering touch.
  for (const ground::AtomTouch& t : base.touches_of(action.start)) {
    if (const auto near = view.interference_near(t.atom, start, t.roles)) return retry_at(*near + eps);
  }
  if (shape.durative) {
    for (const ground::AtomTouch& t : base.touches_of(action.end)) {
      if (const auto near = view.interference_near(t.atom, end, t.roles)) return retry_at(*near + eps - shape.duration);
    }
  }
  // Conditions: at start in the state before it; the invariant from the start's own writes on;
  // at end in the state before the end. A start condition's value stays until its atom's next
  // write.
  for (const ground::Literal& l : shape.start_needs) {
    if (view.value(l.atom, start - 1) != l.positive) {
      const std::int64_t next = view.next_write_after(l.atom, start - 1);
      return retry_at(next > kForever ? Tried::kNever : next + 1);
    }
  }
  auto after_start = [&](AtomId atom, std::int64_t x) {
    for (const auto& [a, v] : shape.start_writes) {
      if (a == atom && view.next_write_after(atom, start) > x) return v;
    }
    return view.value(atom, x);
  };
  if (shape.durative) {
    for (const ground::Literal& l : shape.invariant) {
      if (after_start(l.atom, start) != l.positive) return retry_at(start + 1);
      // The write stays inside the execution until the start reaches it.
      if (const auto write = view.written_otherwise(l.atom, start + 1, end - 1, l.positive)) return retry_at(*write);
    }
    for (const ground::Literal& l : shape.end_needs) {
      if (after_start(l.atom, end - 1) != l.positive) return retry_at(start + 1);
    }
  }
  // Writes: until the next write of the atom, nothing may need it otherwise — unless the need
  // starts later and the path can still write it back in time (an obligation).
  std::vector<Obligation> out;
  for (const Obligation& o : obligations) {
    const bool kept_by_start = std::any_of(shape.start_writes.begin(), shape.start_writes.end(), [&](const auto& w) {
      return w.first == o.atom && w.second == o.value && start <= o.deadline;
    });
    const bool kept_by_end = shape.durative && std::any_of(shape.end_writes.begin(), shape.end_writes.end(), [&](const auto& w) {
      return w.first == o.atom && w.second == o.value && end <= o.deadline;
    });
    if (!kept_by_start && !kept_by_end) out.push_back(o);
  }
  // A need the write falls into lasts until its last state: the start must pass it.
  std::optional<std::int64_t> broken_until;
  auto check_write = [&](AtomId atom, bool value, std::int64_t at, std::int64_t until) {
    view.for_each_need(atom, [&](const AtomNeed& n) {
      if (broken_until || n.value == value || n.to < at || n.from >= until) return;
      if (n.from <= at) {
        broken_until = n.to + 1 - (at - start);  // needed otherwise right now
        return;
      }
      out.push_back({atom, n.value, n.from});
    });
  };
  for (const auto& [atom, value] : shape.start_writes) {
    std::int64_t until = view.next_write_after(atom, start);
    for (const auto& [a, v] : shape.end_writes) {
      if (a == atom && shape.durative) until = std::min(until, end);
    }
    check_write(atom, value, start, until);
  }
  if (shape.durative) {
    for (const auto& [atom, value] : shape.end_writes) check_write(atom, value, end, view.next_write_after(atom, end));
  }
  if (broken_until) return retry_at(*broken_until);
  // The next action starts no earlier than this one: what must be written before cannot be,
  // now or later (the obligations after are the ones before it did not keep, and it keeps
  // fewer the later it starts, plus new ones with later deadlines).
  for (const Obligation& o : out) {
    if (o.deadline < start) return retry_at(Tried::kNever);
  }
  // Of two owed writes of one atom and value, the earlier deadline is the one that matters.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Obligation& a, const Obligation& b) { return a.atom == b.atom && a.value == b.value; }),
            out.end());
  return Tried{std::move(out), 0};
}

// A* on time: the time the path ends plus the relaxed time still needed. (Weights over 1 were
// tried on routes of 3-8 loops: fewer expansions, longer plans, no fewer failures.)
constexpr std::int64_t kRemainingWeight = 1;

struct Fit {
  std::int64_t start;
  std::vector<Obligation> obligations;
  bool undone = false;  // a timed literal undoes one of its writes later
};

bool undone_later(const Timeline& base, const ActionShape& shape, std::int64_t start) {
  auto undone = [&](const std::vector<std::pair<AtomId, bool>>& writes, std::int64_t at) {
    return std::any_of(writes.begin(), writes.end(), [&](const auto& w) { return base.undone_by_timed_literal(w.first, at, w.second); });
  };
  return undone(shape.start_writes, start) || (shape.durative && undone(shape.end_writes, start + shape.duration));
}

// The starts at which whether an action fits may change, in increasing order from not_before
// on: not_before itself, and from every event x on its atoms ε and 1 after it, at its start or
// at its end (x + ε, x + ε − d, x + 1, x + 1 − d). Each event list with each offset is a sorted
// stream; the streams are merged, and a refusal's retry time skips every stream past it
// (binary search), so a train waiting for a busy line skips the line's events in a few steps.
class CandidateStarts {
 public:
  CandidateStarts(const View& view, ActionId id, std::int64_t not_before) : not_before_(not_before) {
    const Timeline& base = view.base();
    const ground::GroundAction& action = base.task().action(id);
    const ActionShape& shape = base.shape(id);
    std::vector<AtomId> atoms;
    for (const ground::AtomTouch& t : base.touches_of(action.start)) atoms.push_back(t.atom);
    if (shape.durative) {
      for (const ground::AtomTouch& t : base.touches_of(action.end)) atoms.push_back(t.atom);
    }
    std::sort(atoms.begin(), atoms.end());
    atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
    for (const AtomId atom : atoms) view.own_event_times(atom, own_);
    for (const auto& [s, e] : base.executions(id)) own_.push_back(e);
    std::sort(own_.begin(), own_.end());
    const std::int64_t eps = base.epsilon();
    const std::int64_t d = shape.duration;
    auto add_streams = [&](const std::vector<std::int64_t>& times) {
      if (times.empty()) return;
      for (const std::int64_t offset : {eps, eps - d, std::int64_t{1}, 1 - d}) streams_.push_back({&times, offset, 0});
    };
    for (const AtomId atom : atoms) add_streams(base.event_times(atom));
    add_streams(own_);
    seek(not_before + 1);
  }

  // The next candidate (each once), nullopt when none is left.
  std::optional<std::int64_t> next() {
    if (!gave_first_) {
      gave_first_ = true;
      return not_before_;
    }
    while (!heads_.empty()) {
      const auto [value, index] = heads_.top();
      heads_.pop();
      push_head(index, streams_[index].at + 1);
      if (value == last_) continue;
      last_ = value;
      return value;
    }
    return std::nullopt;
  }
  // No candidate below t from now on.
  void skip_to(std::int64_t t) {
    gave_first_ = true;
    if (!heads_.empty() && heads_.top().first < t) seek(t);
  }

 private:
  struct Stream {
    const std::vector<std::int64_t>* times;
    std::int64_t offset;
    std::size_t at;
  };
  // Every stream at its first value ≥ t.
  void seek(std::int64_t t) {
    heads_ = {};
    for (std::size_t i = 0; i < streams_.size(); ++i) {
      const std::vector<std::int64_t>& times = *streams_[i].times;
      push_head(i, static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), t - streams_[i].offset) - times.begin()));
    }
  }
  void push_head(std::size_t index, std::size_t at) {
    Stream& stream = streams_[index];
    stream.at = at;
    if (at < stream.times->size()) heads_.emplace((*stream.times)[at] + stream.offset, index);
  }

  std::int64_t not_before_;
  bool gave_first_ = false;
  std::optional<std::int64_t> last_;
  std::vector<std::int64_t> own_;  // the path's events on the atoms and the placed executions' ends
  std::vector<Stream> streams_;
  using Head = std::pair<std::int64_t, std::size_t>;  // value, stream
  std::priority_queue<Head, std::vector<Head>, std::greater<>> heads_;
};

// The starts ≥ not_before at which the action fits, as safe-interval planning takes them: the
// earliest of each run of times at which it fits with the same obligations after it (a later
// run may owe less: a train waiting on its siding until the opposing one has passed, instead of
// entering the single track at once and owing its leaving). At most `most` of them.
std::vector<Fit> fits_by_interval(const View& view, ActionId id, std::int64_t not_before,
                                  const std::vector<Obligation>& obligations, std::size_t most) {
  const ActionShape& shape = view.base().shape(id);
  CandidateStarts candidates(view, id, not_before);
  constexpr std::size_t kMaxTries = 4000;
  std::vector<Fit> out;
  bool in_run = false;
  std::size_t tries = 0;
  for (std::optional<std::int64_t> c = candidates.next(); c && tries < kMaxTries && out.size() < most;
       c = candidates.next(), ++tries) {
    const std::int64_t candidate = *c;
    Tried tried = fits(view, id, candidate, obligations);
    if (!tried.obligations) {
      in_run = false;
      if (tried.retry >= Tried::kNever) break;
      candidates.skip_to(tried.retry);
      continue;
    }
    std::vector<Obligation>& after = *tried.obligations;
    const bool undone = undone_later(view.base(), shape, candidate);
    if (in_run && out.back().obligations == after && out.back().undone == undone) continue;
    // A later run that owes more than an earlier one is no better than waiting within it.
    const bool owes_more = !out.empty() &&
                           std::includes(after.begin(), after.end(), out.back().obligations.begin(), out.back().obligations.end()) &&
                           after.size() > out.back().obligations.size();
    in_run = true;
    if (owes_more) continue;
    out.push_back({candidate, std::move(after), undone});
    // Nothing later can owe less; only a later start can outlast a timed literal.
    if (out.back().obligations.empty() && !undone) break;
  }
  return out;
}

// An atom the path wrote last to `value`, and whether a timed literal undoes that later.
struct ChangedAtom {
  AtomId atom;
  bool value;
  bool overridden;
  auto operator<=>(const ChangedAtom&) const = default;
};

// The path's actions start in order but may overlap (a turnout thrown while the train drives):
// everything they do is in the view, so each is checked against the others as against the
// timeline.
struct Node {
  std::optional<std::size_t> parent;
  ActionId action;
  std::int64_t start = 0;   // also the earliest start of the next action
  std::int64_t finish = 0;  // the latest end on the path
  std::vector<Obligation> obligations;
};

std::vector<PlacedAction> path_to(const std::vector<Node>& nodes, std::size_t n) {
  std::vector<PlacedAction> out;
  for (std::optional<std::size_t> at = n; at && nodes[*at].parent; at = nodes[*at].parent) {
    out.push_back({nodes[*at].action, nodes[*at].start});
  }
  std::reverse(out.begin(), out.end());
  return out;
}

// The atoms the timeline makes true at some time from x on, for any x: those true for good once,
// the others by the last state they are true in, latest first (on a busy line most of the
// timeline lies before x, and a scan of every atom per node was a tenth of the weave).
class TrueLater {
 public:
  explicit TrueLater(const Timeline& base) : forever_((base.task().atoms.size() + 63) / 64, 0) {
    for (const AtomId a : base.task().atoms.ids()) {
      const std::int64_t last = base.last_true(a);
      if (last >= kForever) {
        set(forever_, a, true);
      } else if (last >= 0) {
        until_.emplace_back(last, a);
      }
    }
    std::sort(until_.begin(), until_.end(), std::greater<>());
  }

  State at(std::int64_t x) const {
    State s = forever_;
    for (auto it = until_.begin(); it != until_.end() && it->first >= x; ++it) set(s, it->second, true);
    return s;
  }

 private:
  State forever_;
  std::vector<std::pair<std::int64_t, AtomId>> until_;
};

// The state the heuristic sees at time x: the path's own atoms as it left them, every other
// atom true if the timeline makes it true at some time from x on (optimistic).
State estimate_state(const TrueLater& later, const std::vector<std::pair<AtomId, bool>>& own, std::int64_t x) {
  State s = later.at(x);
  for (const auto& [atom, value] : own) set(s, atom, value);
  return s;
}

bool goal_reached(const View& view, const std::vector<ground::Literal>& goals) {
  return std::all_of(goals.begin(), goals.end(), [&](const ground::Literal& l) { return view.value(l.atom, kForever) == l.positive; });
}

}  // namespace

bool out_of_limits(const TimedGroupLimits& limits) {
  if (limits.interrupted != nullptr && limits.interrupted->load()) return true;
  if (limits.abandoned != nullptr && limits.abandoned->load()) return true;
  if (std::chrono::steady_clock::now() <= limits.deadline) return false;
  if (limits.cut_short != nullptr) *limits.cut_short = true;
  return true;
}

namespace {

// One group's search: nodes, the best time per own state and obligations, the open list.
class GroupSearch {
 public:
  GroupSearch(const Timeline& timeline, const MacroTask& macros, GroupEstimates& estimates,
              const std::function<bool(ground::ActionId)>& shared)
      : timeline_(timeline), macros_(macros), estimates_(estimates), shared_(macros.macros().size(), false),
        true_later_(timeline) {
    for (const MacroId m : macros.macros().ids()) shared_[m] = shared(macros.macro(m).action);
  }

  // With helpful actions first; where that runs out of nodes (a train that must step aside
  // into a siding its relaxed plan does not need), again with every applicable action.
  std::optional<std::vector<PlacedAction>> run(std::int64_t not_before, const std::vector<Debt>& owed,
                                               const TimedGroupLimits& limits) {
    if (auto path = run_once(not_before, owed, limits)) return path;
    if (limits.helpful_only || !open_.empty() || out_of_limits(limits)) return std::nullopt;
    nodes_.clear();
    best_.clear();
    open_ = {};
    overlay_.clear();
    on_overlay_.clear();
    every_successor_ = true;
    return run_once(not_before, owed, limits);
  }

 private:
  std::optional<std::vector<PlacedAction>> run_once(std::int64_t not_before, const std::vector<Debt>& owed,
                                                    const TimedGroupLimits& limits) {
    nodes_.push_back({std::nullopt, ActionId{}, not_before, not_before, owed});
    open_.emplace(not_before, 0, 0);
    for (std::size_t expanded = 0; !open_.empty() && expanded < limits.max_expansions; ++expanded) {
      const std::size_t n = std::get<2>(open_.top());
      open_.pop();
      if ((expanded & 15U) == 0 && out_of_limits(limits)) return std::nullopt;
      if (limits.expanded != nullptr) ++*limits.expanded;
      if (std::optional<std::vector<PlacedAction>> done = expand(n)) return done;
    }
    return std::nullopt;
  }

  // Expands node n; its path if it reaches the goal with nothing owed.
  std::optional<std::vector<PlacedAction>> expand(std::size_t n) {
    move_overlay_to(n);
    PathOverlay& overlay = overlay_;
    const View view(timeline_, overlay);
    if (nodes_[n].obligations.empty() && goal_reached(view, estimates_.goal().front().literals)) return path_to(nodes_, n);
    const State state = estimate(overlay, nodes_[n].start);
    const std::optional<GroupEstimates::RelaxedPlan>& relaxed = estimates_.relaxed_plan(state);
    if (!relaxed) return std::nullopt;
    const std::uint64_t count = relaxed->size;
    IdVector<MacroId, bool> helpful(macros_.macros().size(), false);
    for (const MacroId m : relaxed->helpful) helpful[m] = true;
    // The second round also tries what the state at the node's own time allows, before its
    // path's later effects: an action that must run while another does (a fuse mended while
    // the match lit just before still burns).
    std::optional<State> now;
    if (every_successor_) {
      now = state;
      for (const AtomId a : timeline_.task().atoms.ids()) {
        if (view.value(a, nodes_[n].start)) set(*now, a, true);
      }
    }
    const std::size_t before = nodes_.size();
    const std::vector<MacroId> preferred = successors(state, now ? &*now : nullptr, helpful, nodes_[n]);
    auto try_all = [&](const std::vector<MacroId>& list) {
      for (const MacroId m : list) {
        const ActionId id = macros_.macro(m).action;
        for (Fit& fit : fits_by_interval(view, id, nodes_[n].start, nodes_[n].obligations, kIntervalsPerAction)) {
          add_child(n, overlay, id, std::move(fit), count);
        }
      }
    };
    try_all(preferred);
    // In the second round, where none of those fits (the match the relaxed plan picks is burnt
    // out), every applicable action is tried.
    if (every_successor_ && nodes_.size() == before) {
      std::vector<MacroId> rest;
      for (const MacroId m : macros_.applicable(state)) {
        if (std::find(preferred.begin(), preferred.end(), m) == preferred.end()) rest.push_back(m);
      }
      try_all(enabling_only(state, std::move(rest)));
    }
    return std::nullopt;
  }

  // FF's helpful actions among the applicable ones, and those that write back what is owed;
  // every applicable one where neither is. In the second round (every_successor_), also those
  // that touch what the node's action touched: stepping aside, setting the turnout one is at;
  // and the ones applicable in `now`, the state at the node's time.
  std::vector<MacroId> successors(const State& state, const State* now, const IdVector<MacroId, bool>& helpful,
                                  const Node& node) const {
    const std::vector<Obligation>& owed = node.obligations;
    std::vector<MacroId> all = macros_.applicable(state);
    if (now != nullptr) {
      for (const MacroId m : macros_.applicable(*now)) {
        if (std::find(all.begin(), all.end(), m) == all.end()) all.push_back(m);
      }
    }
    auto pays = [&](MacroId m) {
      const ActionShape& shape = timeline_.shape(macros_.macro(m).action);
      auto writes = [&](const Obligation& o, const std::vector<std::pair<AtomId, bool>>& list) {
        return std::any_of(list.begin(), list.end(), [&](const auto& w) { return w.first == o.atom && w.second == o.value; });
      };
      return std::any_of(owed.begin(), owed.end(),
                         [&](const Obligation& o) { return writes(o, shape.start_writes) || writes(o, shape.end_writes); });
    };
    std::vector<bool> near(timeline_.task().atoms.size(), false);
    if (every_successor_ && node.parent) {
      const ground::GroundAction& last = timeline_.task().action(node.action);
      for (const ground::HappeningId h : {last.start, last.end}) {
        for (const ground::AtomTouch& t : timeline_.touches_of(h)) near[t.atom.index()] = true;
      }
    }
    auto touches_near = [&](MacroId m) {
      const ground::GroundAction& action = timeline_.task().action(macros_.macro(m).action);
      for (const ground::HappeningId h : {action.start, action.end}) {
        for (const ground::AtomTouch& t : timeline_.touches_of(h)) {
          if (near[t.atom.index()]) return true;
        }
      }
      return false;
    };
    std::vector<MacroId> preferred;
    std::copy_if(all.begin(), all.end(), std::back_inserter(preferred),
                 [&](MacroId m) { return helpful[m] || pays(m) || (every_successor_ && touches_near(m)); });
    return preferred.empty() ? enabling_only(state, std::move(all)) : preferred;
  }

  // Of these applicable macros, the group's own ones and the shared ones that enable one of its
  // own: a shared action's add is the one start condition an own macro lacks in `state` (the
  // turnout at the junction a train stands at, not one across the network, which only makes a
  // debt to the trains placed before).
  std::vector<MacroId> enabling_only(const State& state, std::vector<MacroId> list) const {
    if (std::none_of(list.begin(), list.end(), [&](MacroId m) { return shared_[m]; })) return list;
    std::vector<bool> wanted(timeline_.task().atoms.size(), false);
    for (const MacroId o : macros_.macros().ids()) {
      if (shared_[o]) continue;
      std::optional<AtomId> lacking;
      bool more = false;
      for (const ground::Literal& l : macros_.macro(o).before) {
        if (test(state, l.atom) == l.positive) continue;
        more = more || lacking.has_value() || !l.positive;
        lacking = l.atom;
      }
      if (lacking && !more) wanted[lacking->index()] = true;
    }
    auto enables = [&](MacroId m) {
      const MacroAction& macro = macros_.macro(m);
      auto any_wanted = [&](const std::vector<AtomId>& adds) {
        return std::any_of(adds.begin(), adds.end(), [&](AtomId a) { return wanted[a.index()]; });
      };
      return any_wanted(macro.start_adds) || any_wanted(macro.end_adds);
    };
    std::erase_if(list, [&](MacroId m) { return shared_[m] && !enables(m); });
    return list;
  }

  // Brings overlay_ to node n's path. What it holds of the path before stays (best-first search
  // mostly goes on from a child of the node it expanded last): only the rest is taken back and
  // the new part added, in path order, so the overlay is the one a build from scratch makes (on
  // paths of 300 actions, the builds were a tenth of the weave).
  void move_overlay_to(std::size_t n) {
    std::vector<std::size_t> chain;  // n's path, the root's child first
    for (std::optional<std::size_t> at = n; at && nodes_[*at].parent; at = nodes_[*at].parent) chain.push_back(*at);
    std::reverse(chain.begin(), chain.end());
    std::size_t common = 0;
    while (common < chain.size() && common < on_overlay_.size() && on_overlay_[common].node == chain[common]) ++common;
    if (common < on_overlay_.size()) {
      overlay_.rollback(on_overlay_[common].mark);
      on_overlay_.resize(common);
    }
    for (std::size_t i = common; i < chain.size(); ++i) {
      on_overlay_.push_back({chain[i], overlay_.mark()});
      const Node& node = nodes_[chain[i]];
      emit_execution(timeline_.task(), timeline_.shape(node.action), timeline_.all_touches(), node.action, node.start, overlay_);
    }
  }

  // `overlay` is node n's path's: the child's action is added to it for a while.
  void add_child(std::size_t n, PathOverlay& overlay, ActionId id, Fit fit, std::uint64_t parent_count) {
    const std::int64_t finish = std::max(nodes_[n].finish, fit.start + timeline_.shape(id).duration);
    const std::size_t parent_mark = overlay.mark();
    emit_execution(timeline_.task(), timeline_.shape(id), timeline_.all_touches(), id, fit.start, overlay);
    struct Rollback {
      PathOverlay& overlay;
      std::size_t mark;
      ~Rollback() { overlay.rollback(mark); }
    } rollback{overlay, parent_mark};
    // The key: what the path changed for good (a turnout thrown and thrown back is no change),
    // and which of its last writes a timed literal undoes later (a goal a timed literal takes
    // away after the path reached it is not reached).
    std::vector<ChangedAtom> changed;
    for (const auto& [atom, write] : overlay.last_writes()) {
      const bool overridden = timeline_.undone_by_timed_literal(atom, write.time, write.value);
      if (overridden || timeline_.value(atom, fit.start) != write.value) changed.push_back({atom, write.value, overridden});
    }
    auto key = std::make_pair(std::move(changed), fit.obligations);
    std::vector<Reached>& reached = best_[std::move(key)];
    const Reached now{fit.start, finish};
    if (std::any_of(reached.begin(), reached.end(), [&](const Reached& r) { return r.dominates(now); })) return;
    const std::optional<std::int64_t> left = estimates_.time_to_goal(estimate(overlay, fit.start));
    if (!left) return;
    std::erase_if(reached, [&](const Reached& r) { return now.dominates(r); });
    reached.push_back(now);
    // Ties go to fewer actions left (the parent's FF count) and less owed.
    const std::uint64_t count = parent_count + fit.obligations.size();
    nodes_.push_back({n, id, fit.start, finish, std::move(fit.obligations)});
    open_.emplace(finish + kRemainingWeight * *left, count, nodes_.size() - 1);
  }

  // The state the heuristics see at time x. In the second round it is more optimistic: what the
  // path makes true at x or later counts, though a later write of its own takes it away (a fuse
  // can still be mended while the match lit before burns).
  State estimate(const PathOverlay& overlay, std::int64_t x) const {
    State s = estimate_state(true_later_, overlay.own_state(), x);
    if (every_successor_) {
      for (const AtomId a : overlay.true_from(x)) set(s, a, true);
    }
    return s;
  }

  static constexpr std::size_t kIntervalsPerAction = 3;

  const Timeline& timeline_;
  const MacroTask& macros_;
  GroupEstimates& estimates_;
  IdVector<MacroId, bool> shared_;  // about no group's object (a turnout)
  const TrueLater true_later_;
  std::vector<Node> nodes_;
  PathOverlay overlay_;  // the path of the node being expanded
  struct OnOverlay {
    std::size_t node;
    std::size_t mark;  // the overlay's mark before the node's action
  };
  std::vector<OnOverlay> on_overlay_;  // the nodes whose actions overlay_ holds, in path order
  bool every_successor_ = false;
  // When a node had its own state and obligations: the start of its last action (the next one
  // starts no earlier) and the latest end on its path (when what it wrote holds).
  struct Reached {
    std::int64_t start;
    std::int64_t finish;
    bool dominates(const Reached& other) const { return start <= other.start && finish <= other.finish; }
  };
  // By own state and obligations: the times the nodes had them at that no other node beat on
  // both counts (a node later on both is dominated: it could have waited). By the start alone,
  // a train's way round through a shorter track was lost: entering the line at the same time
  // from its own track, it arrived 0.37 later and missed its crossing (6 x 6 route, seed 1).
  std::map<std::pair<std::vector<ChangedAtom>, std::vector<Obligation>>, std::vector<Reached>> best_;
  using Entry = std::tuple<std::int64_t, std::uint64_t, std::size_t>;  // time + remaining, count, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_;
};

}  // namespace

std::optional<std::vector<PlacedAction>> plan_group(const Timeline& timeline, const MacroTask& macros,
                                                    GroupEstimates& estimates, std::int64_t not_before,
                                                    const std::function<bool(ground::ActionId)>& shared,
                                                    const TimedGroupLimits& limits) {
  // The timeline's debts this group can pay (it has an action writing the atom that way).
  std::vector<Debt> owed;
  for (const Debt& d : timeline.debts()) {
    const bool payable = std::any_of(macros.macros().begin(), macros.macros().end(), [&](const MacroAction& m) {
      const ActionShape& shape = timeline.shape(m.action);
      auto writes = [&](const std::vector<std::pair<AtomId, bool>>& list) {
        return std::find(list.begin(), list.end(), std::make_pair(d.atom, d.value)) != list.end();
      };
      return writes(shape.start_writes) || writes(shape.end_writes);
    });
    if (payable) owed.push_back(d);
  }
  return GroupSearch(timeline, macros, estimates, shared).run(not_before, owed, limits);
}

}  // namespace dartplan::solve::search
