// SplitMix64 (Steele, Lea and Flood 2014): a tiny fixed-seed generator, so
// that benchmarks and property tests see the same seas, maps and traffic on
// every run and every machine (std::uniform_real_distribution's output is
// not fixed by the standard). Not for anything that needs good statistics.
#pragma once

#include <cstdint>

namespace helmsman {

struct SplitMix64 {
  uint64_t state;

  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi): the top 53 bits as a fraction.
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi] (modulo bias, negligible for small ranges).
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
};

}  // namespace helmsman
