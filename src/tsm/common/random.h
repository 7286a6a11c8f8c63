#pragma once
// Portable seeded random numbers: the same seed gives the same stream on
// every platform and standard library (std:: distributions do not).
// SplitMix64 (Steele, Lea & Flood 2014) seeding a xoshiro256** engine
// (Blackman & Vigna 2018); normals by Marsaglia's polar method.
#include <cstdint>

namespace tsm {

class Rng {
 public:
  /// Stream `stream` of seed `seed`: different (seed, stream) pairs give
  /// independent-looking streams, so sample i of a study can use stream i.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  /// Next 64 random bits.
  std::uint64_t NextU64();
  /// Uniform on [0, 1) with 53 random bits.
  double Uniform();
  /// Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal N(0, 1).
  double Normal();

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace tsm
