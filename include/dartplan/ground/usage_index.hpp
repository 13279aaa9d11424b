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
    // A counting sort by key (keys are dense), then each key's few values sorted and made
    // unique: linear, where sorting the pairs took half of grounding a VL railway task
    // (`dartplan ground` on the paper suite's disrupted p191: 10.2 s, 5.1-5.6 s without).
    std::vector<std::uint32_t> start(num_keys + 1, 0);
    for (const auto& entry : entries) ++start[entry.first.index() + 1];
    for (std::size_t k = 0; k < num_keys; ++k) start[k + 1] += start[k];
    std::vector<Value> placed(entries.size());
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (const auto& [key, value] : entries) placed[next[key.index()]++] = value;
    UsageIndex index;
    index.offsets_.assign(num_keys + 1, 0);
    index.values_.reserve(entries.size());
    for (std::size_t k = 0; k < num_keys; ++k) {
      const auto first = placed.begin() + start[k];
      auto last = placed.begin() + start[k + 1];
      std::sort(first, last);
      last = std::unique(first, last);
      index.values_.insert(index.values_.end(), first, last);
      index.offsets_[k + 1] = static_cast<std::uint32_t>(index.values_.size());
    }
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
