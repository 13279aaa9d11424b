#include "tuple_table.hpp"

namespace dartplan::ground {

std::size_t TupleTable::Hash::operator()(const std::vector<std::uint32_t>& key) const noexcept {
  // FNV-1a over the 32-bit words, then a final mix: cheap, and spreads small object ids well.
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::uint32_t word : key) {
    h ^= word;
    h *= 1099511628211ULL;
  }
  h ^= h >> 29;
  return static_cast<std::size_t>(h);
}

void TupleTable::fill_scratch(std::uint32_t head, std::span<const std::uint32_t> args) const {
  scratch_.clear();
  scratch_.push_back(head);
  scratch_.insert(scratch_.end(), args.begin(), args.end());
}

std::uint32_t TupleTable::intern(std::uint32_t head, std::span<const std::uint32_t> args) {
  fill_scratch(head, args);
  const auto [it, inserted] = ids_.try_emplace(scratch_, static_cast<std::uint32_t>(tuples_.size()));
  if (inserted) tuples_.push_back(&it->first);
  return it->second;
}

std::optional<std::uint32_t> TupleTable::find(std::uint32_t head, std::span<const std::uint32_t> args) const {
  fill_scratch(head, args);
  const auto it = ids_.find(scratch_);
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

}  // namespace dartplan::ground
