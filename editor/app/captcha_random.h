// The random stream of a CAPTCHA batch. std::mt19937_64's output sequence is fixed by the
// C++ standard, but std::uniform_real_distribution and friends are not (libstdc++ and libc++
// draw differently), so the distributions are our own: a seed gives the same batch with
// every standard library.
#pragma once

#include <cstdint>
#include <random>

#include "core/base/types.h"

namespace geotext::editor {

using CaptchaRng = std::mt19937_64;

// SplitMix64 (Steele, Lea & Flood 2014): spreads (seed, index) into independent-looking
// seeds, so image i of a batch does not depend on how many draws image i-1 took.
inline uint64_t mix_seed(uint64_t seed, uint64_t index) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1): the top 53 bits of one draw.
inline double uniform01(CaptchaRng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
// Uniform in [lo, hi).
inline double uniform(CaptchaRng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
// Uniform integer in [0, n), n >= 1, without modulo bias (rejection of the top remainder).
inline uint64_t uniform_index(CaptchaRng& rng, uint64_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t r = rng();
  while (r >= limit) r = rng();
  return r % n;
}
inline bool coin(CaptchaRng& rng, double p_true = 0.5) { return uniform01(rng) < p_true; }

}  // namespace geotext::editor
