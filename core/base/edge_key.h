// One 64-bit hash key per mesh edge, for maps and sorts over edges given by vertex indices
// (non-negative ints).
#pragma once

#include <algorithm>
#include <cstdint>

namespace geotext {

// The directed edge a -> b: a in the high 32 bits, b in the low ones.
inline uint64_t directed_edge_key(int a, int b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// The undirected edge {a, b}: the same key for both directions (smaller index first).
inline uint64_t undirected_edge_key(int a, int b) {
  return directed_edge_key(std::min(a, b), std::max(a, b));
}

}  // namespace geotext
