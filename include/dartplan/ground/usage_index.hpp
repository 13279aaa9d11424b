#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace dartplan::ground {

// For each key (an AtomId or FluentId), the sorted, distinct values that use it, stored
// compressed (one offset per key into one flat array), so indexing every happening by every
// atom it touches costs memory linear in the total number of touches.
template <class Key, class Value>
class UsageIndex {
 public:
  UsageIndex() = default;

  // `entries` are (key, value) pairs, in any order, duplicates allowed.
  static UsageIndex build(std::size_t num_keys, std::vector<std::pair<Key, Value>> entries) {
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    UsageIndex index;
    index.offsets_.assign(num_keys + 1, 0);
    index.values_.reserve(entries.size());
    for (const auto& [key, value] : entries) {
      ++index.offsets_[key.index() + 1];
      index.values_.push_back(value);
    }
    for (std::size_t k = 0; k < num_keys; ++k) index.offsets_[k + 1] += index.offsets_[k];
    return index;
  }

  std::span<const Value> operator[](Key key) const {
    const std::size_t k = key.index();
    if (k + 1 >= offsets_.size()) return {};
    return {values_.data() + offsets_[k], values_.data() + offsets_[k + 1]};
  }
  std::size_t num_entries() const { return values_.size(); }

 private:
  std::vector<std::uint32_t> offsets_;
  std::vector<Value> values_;
};

}  // namespace dartplan::ground
