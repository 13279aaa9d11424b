#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace dartplan::ground {

// Interns tuples of small integers (a head, such as a predicate or an action variant, and
// object arguments) into dense ids 0, 1, 2, ... . One mechanism for ground atoms, fluents,
// static facts and the instances already made.
class TupleTable {
 public:
  // The id of (head, args...), new if it was not there.
  std::uint32_t intern(std::uint32_t head, std::span<const std::uint32_t> args);
  std::optional<std::uint32_t> find(std::uint32_t head, std::span<const std::uint32_t> args) const;

  std::size_t size() const { return tuples_.size(); }
  std::uint32_t head(std::uint32_t id) const { return (*tuples_[id])[0]; }
  std::span<const std::uint32_t> args(std::uint32_t id) const {
    const std::vector<std::uint32_t>& t = *tuples_[id];
    return {t.data() + 1, t.size() - 1};
  }

 private:
  struct Hash {
    std::size_t operator()(const std::vector<std::uint32_t>& key) const noexcept;
  };
  void fill_scratch(std::uint32_t head, std::span<const std::uint32_t> args) const;

  std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, Hash> ids_;
  std::vector<const std::vector<std::uint32_t>*> tuples_;  // into ids_' keys, which never move
  mutable std::vector<std::uint32_t> scratch_;
};

}  // namespace dartplan::ground
