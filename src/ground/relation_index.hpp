#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "tuple_table.hpp"

namespace dartplan::ground {

// A growing set of tuples of one TupleTable (the static facts, or the atoms reached so far),
// indexed by head and by (head, argument position, object), so that a join looks up the
// tuples that agree with what is bound instead of scanning them all.
class RelationIndex {
 public:
  explicit RelationIndex(const TupleTable& table) : table_(table) {}

  void add(std::uint32_t id);
  bool contains(std::uint32_t id) const { return id < member_.size() && member_[id]; }

  std::span<const std::uint32_t> with_head(std::uint32_t head) const;
  std::span<const std::uint32_t> with_arg(std::uint32_t head, std::size_t position, std::uint32_t object) const;
  std::size_t size() const { return count_; }

 private:
  static std::uint64_t key(std::uint32_t head, std::size_t position, std::uint32_t object) {
    return (static_cast<std::uint64_t>(head) << 40) ^ (static_cast<std::uint64_t>(position) << 32) ^ object;
  }

  const TupleTable& table_;
  std::vector<bool> member_;
  std::vector<std::vector<std::uint32_t>> by_head_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> by_arg_;
  std::size_t count_ = 0;
};

}  // namespace dartplan::ground
