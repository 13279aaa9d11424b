#include "tuple_table.hpp"

#include <algorithm>

namespace dartplan::ground {

namespace {

constexpr std::uint64_t kIdMask = 0xffffffffULL;

std::uint64_t mix(std::uint64_t h) {
  // The finaliser of MurmurHash3: every input bit reaches the low bits the table indexes by.
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

}  // namespace

std::uint64_t TupleTable::hash_of(std::uint32_t head, std::span<const std::uint32_t> args) {
  std::uint64_t h = mix(head + (static_cast<std::uint64_t>(args.size()) << 32));
  for (const std::uint32_t word : args) h = mix(h ^ word);
  return h;
}

bool TupleTable::holds(std::uint32_t id, std::uint32_t head, std::span<const std::uint32_t> args) const {
  const std::uint32_t begin = offsets_[id];
  if (offsets_[id + 1] - begin != args.size() + 1 || words_[begin] != head) return false;
  return std::equal(args.begin(), args.end(), words_.begin() + begin + 1);
}

std::size_t TupleTable::slot_of(std::uint64_t hash, std::uint32_t head, std::span<const std::uint32_t> args) const {
  const std::size_t mask = slots_.size() - 1;
  const std::uint64_t tag = hash & ~kIdMask;
  for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
    const std::uint64_t slot = slots_[s];
    if (slot == 0) return s;
    if ((slot & ~kIdMask) == tag && holds(static_cast<std::uint32_t>((slot & kIdMask) - 1), head, args)) return s;
  }
}

void TupleTable::grow() {
  std::vector<std::uint64_t> old(slots_.size() * 2, 0);
  old.swap(slots_);
  const std::size_t mask = slots_.size() - 1;
  for (const std::uint64_t slot : old) {
    if (slot == 0) continue;
    // The low bits of the hash are not kept: recompute from the tuple.
    const auto id = static_cast<std::uint32_t>((slot & kIdMask) - 1);
    const std::uint64_t hash = hash_of(head(id), args(id));
    std::size_t s = hash & mask;
    while (slots_[s] != 0) s = (s + 1) & mask;
    slots_[s] = slot;
  }
}

std::uint32_t TupleTable::intern(std::uint32_t head, std::span<const std::uint32_t> args) {
  const std::uint64_t hash = hash_of(head, args);
  std::size_t s = slot_of(hash, head, args);
  if (slots_[s] != 0) return static_cast<std::uint32_t>((slots_[s] & kIdMask) - 1);
  const auto id = static_cast<std::uint32_t>(size());
  words_.push_back(head);
  words_.insert(words_.end(), args.begin(), args.end());
  offsets_.push_back(static_cast<std::uint32_t>(words_.size()));
  // At most half full: linear probing stays short.
  if (2 * (size() + 1) > slots_.size()) {
    grow();
    s = slot_of(hash, head, args);  // the new tuple is not in the table yet: its empty slot
  }
  slots_[s] = (hash & ~kIdMask) | (static_cast<std::uint64_t>(id) + 1);
  return id;
}

std::optional<std::uint32_t> TupleTable::find(std::uint32_t head, std::span<const std::uint32_t> args) const {
  const std::uint64_t slot = slots_[slot_of(hash_of(head, args), head, args)];
  if (slot == 0) return std::nullopt;
  return static_cast<std::uint32_t>((slot & kIdMask) - 1);
}

}  // namespace dartplan::ground
