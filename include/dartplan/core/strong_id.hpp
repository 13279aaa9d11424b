#pragma once

// Dense ids typed by the table they index, and vectors indexed only by their own kind of id, so
// that an atom id cannot index the actions and a loop counter cannot index either.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <utility>
#include <vector>

namespace dartplan {

// A dense index into one table, typed so that ids of different tables cannot be mixed up.
template <class Tag>
class StrongId {
 public:
  constexpr StrongId() = default;
  constexpr explicit StrongId(std::uint32_t index) : index_(index) {}
  constexpr explicit StrongId(std::size_t index) : index_(static_cast<std::uint32_t>(index)) {}
  constexpr std::size_t index() const { return index_; }
  constexpr auto operator<=>(const StrongId&) const = default;

 private:
  std::uint32_t index_ = 0;
};

// The id as the 32-bit number it is stored as: for keys of tuple tables and hashes that pack ids
// of several kinds into one row, never for indexing.
template <class Tag>
constexpr std::uint32_t packed(StrongId<Tag> id) {
  return static_cast<std::uint32_t>(id.index());
}

// The ids 0 .. n-1 of one table, for range-for loops.
template <class Id>
class IdRange {
 public:
  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Id;
    using difference_type = std::ptrdiff_t;
    using pointer = const Id*;
    using reference = Id;
    iterator() = default;
    explicit iterator(std::size_t i) : i_(i) {}
    Id operator*() const { return Id{i_}; }
    iterator& operator++() {
      ++i_;
      return *this;
    }
    iterator operator++(int) {
      iterator copy = *this;
      ++i_;
      return copy;
    }
    bool operator==(const iterator&) const = default;

   private:
    std::size_t i_ = 0;
  };
  explicit IdRange(std::size_t size) : size_(size) {}
  iterator begin() const { return iterator(0); }
  iterator end() const { return iterator(size_); }
  std::size_t size() const { return size_; }

 private:
  std::size_t size_;
};

// A vector indexed by one kind of id.
template <class Id, class T>
class IdVector {
 public:
  using value_type = T;
  using iterator = typename std::vector<T>::iterator;
  using const_iterator = typename std::vector<T>::const_iterator;

  IdVector() = default;
  explicit IdVector(std::size_t n) : items_(n) {}
  IdVector(std::size_t n, const T& value) : items_(n, value) {}
  IdVector(std::initializer_list<T> items) : items_(items) {}

  // vector<bool>'s proxies too.
  typename std::vector<T>::reference operator[](Id id) { return items_[id.index()]; }
  typename std::vector<T>::const_reference operator[](Id id) const { return items_[id.index()]; }

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  IdRange<Id> ids() const { return IdRange<Id>(items_.size()); }
  // The id the next push_back gets.
  Id next_id() const { return Id{items_.size()}; }

  iterator begin() { return items_.begin(); }
  iterator end() { return items_.end(); }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  typename std::vector<T>::reference back() { return items_.back(); }
  typename std::vector<T>::const_reference back() const { return items_.back(); }

  void push_back(T item) { items_.push_back(std::move(item)); }
  template <class... Args>
  decltype(auto) emplace_back(Args&&... args) {
    return items_.emplace_back(std::forward<Args>(args)...);
  }
  void reserve(std::size_t n) { items_.reserve(n); }
  void resize(std::size_t n) { items_.resize(n); }
  void assign(std::size_t n, const T& value) { items_.assign(n, value); }
  void clear() { items_.clear(); }

  bool operator==(const IdVector&) const = default;

 private:
  std::vector<T> items_;
};

}  // namespace dartplan

template <class Tag>
struct std::hash<dartplan::StrongId<Tag>> {
  std::size_t operator()(const dartplan::StrongId<Tag>& id) const noexcept { return std::hash<std::size_t>{}(id.index()); }
};
