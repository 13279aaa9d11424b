#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace dartplan::ground {

// Interns tuples of small integers (a head, such as a predicate or an action variant, and
// object arguments) into dense ids 0, 1, 2, ... . One mechanism for ground atoms, fluents,
// static facts and the instances already made.
//
// The tuples lie end to end in one array, found through an open-addressing table of (hash, id)
// slots: a lookup touches a slot and the tuple itself, where a node-based map touched a bucket,
// a node and the node's own array (the grounder's largest cost on the VL railway instances).
class TupleTable {
 public:
  // The id of (head, args...), new if it was not there; `args` must not lie in this table.
  std::uint32_t intern(std::uint32_t head, std::span<const std::uint32_t> args);
  std::optional<std::uint32_t> find(std::uint32_t head, std::span<const std::uint32_t> args) const;

  std::size_t size() const { return offsets_.size() - 1; }
  std::uint32_t head(std::uint32_t id) const { return words_[offsets_[id]]; }
  // Valid until the next intern (the array may move).
  std::span<const std::uint32_t> args(std::uint32_t id) const {
    return {words_.data() + offsets_[id] + 1, offsets_[id + 1] - offsets_[id] - 1};
  }

 private:
  static std::uint64_t hash_of(std::uint32_t head, std::span<const std::uint32_t> args);
  // The slot holding (head, args), or the empty slot where it would go.
  std::size_t slot_of(std::uint64_t hash, std::uint32_t head, std::span<const std::uint32_t> args) const;
  bool holds(std::uint32_t id, std::uint32_t head, std::span<const std::uint32_t> args) const;
  void grow();

  std::vector<std::uint32_t> words_;         // every tuple, head first, one after another
  std::vector<std::uint32_t> offsets_{0};    // by id: where its tuple starts; one past the last at the end
  std::vector<std::uint64_t> slots_ = std::vector<std::uint64_t>(16, 0);  // hash's high half, id + 1; 0 is empty
};

}  // namespace dartplan::ground
