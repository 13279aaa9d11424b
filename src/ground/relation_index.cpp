#include "relation_index.hpp"

namespace dartplan::ground {

void RelationIndex::add(std::uint32_t id) {
  if (contains(id)) return;
  if (member_.size() <= id) member_.resize(id + 1, false);
  member_[id] = true;
  ++count_;
  const std::uint32_t head = table_.head(id);
  if (by_head_.size() <= head) by_head_.resize(head + 1);
  by_head_[head].push_back(id);
  const std::span<const std::uint32_t> args = table_.args(id);
  for (std::size_t i = 0; i < args.size(); ++i) by_arg_[key(head, i, args[i])].push_back(id);
}

std::span<const std::uint32_t> RelationIndex::with_head(std::uint32_t head) const {
  if (head >= by_head_.size()) return {};
  return by_head_[head];
}

std::span<const std::uint32_t> RelationIndex::with_arg(std::uint32_t head, std::size_t position,
                                                       std::uint32_t object) const {
  const auto it = by_arg_.find(key(head, position, object));
  if (it == by_arg_.end()) return {};
  return it->second;
}

}  // namespace dartplan::ground
