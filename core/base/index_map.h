// Non-negative int keys (mesh face or vertex indices) -> int values in one open-addressing
// array with linear probing. The searches over a patch's neighbourhood (the offset field's
// Dijkstra, the labelling's flood) meet a few thousand faces of a mesh of millions, each
// asked about several times: std::unordered_map allocates a node for every one, this
// allocates only when it doubles. Boost 1.74 (Debian's) has no flat map, and an array
// over the whole mesh would cost O(mesh) per call.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/base/errors.h"

namespace geotext {

class IndexMap {
 public:
  IndexMap() : IndexMap(0) {}
  explicit IndexMap(std::size_t expected) { rehash(capacity_for(expected)); }

  // The value at `key` (>= 0), inserting `value` when there is none; second: inserted.
  std::pair<int*, bool> emplace(int key, int value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    Slot& s = slots_[slot_of(key)];
    if (s.key == key) return {&s.value, false};
    s = {key, value};
    ++size_;
    return {&s.value, true};
  }
  // The value at `key`, or -1 when there is none.
  int find(int key) const {
    const Slot& s = slots_[slot_of(key)];
    return s.key == key ? s.value : -1;
  }
  bool contains(int key) const { return slots_[slot_of(key)].key == key; }
  std::size_t size() const { return size_; }

  // Calls f(key, value) for every entry, in slot order (not insertion order).
  template <class F>
  void for_each(F f) const {
    for (const Slot& s : slots_)
      if (s.key >= 0) f(s.key, s.value);
  }

 private:
  struct Slot {
    int key = -1;  // -1: empty
    int value = 0;
  };
  static std::size_t capacity_for(std::size_t expected) {
    std::size_t c = 16;
    while (c < 2 * expected) c *= 2;
    return c;
  }
  // The slot holding `key`, or the empty one where it would go.
  std::size_t slot_of(int key) const {
    GEOTEXT_ASSERT(key >= 0, "IndexMap: keys are indices, >= 0");  // -1 marks an empty slot
    // Fibonacci hashing: neighbouring indices land far apart.
    std::size_t i = static_cast<std::size_t>((static_cast<uint64_t>(static_cast<uint32_t>(key)) *
                                              0x9E3779B97F4A7C15ull) >> shift_);
    const std::size_t mask = slots_.size() - 1;
    while (slots_[i].key >= 0 && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{});
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c /= 2) --shift_;
    size_ = 0;
    for (const Slot& s : old)
      if (s.key >= 0) slots_[slot_of(s.key)] = s, ++size_;
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  int shift_ = 64;
};

}  // namespace geotext
