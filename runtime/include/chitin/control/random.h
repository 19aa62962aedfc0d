// Reproducible random streams for transmission channels.
//
// Every noisy channel owns its own generator, seeded from the experiment seed
// and the channel's full dotted path (plus a purpose tag, "noise" or
// "dropout"). Nothing is shared between channels, so a channel's sequence does
// not depend on which other channels exist or on the order they are evaluated,
// and the same (seed, path) gives the same numbers on every backend.
//
//   key   = mix64(fnv1a64(path + "#" + purpose) ^ mix64(seed + 0x9E3779B97F4A7C15))
//   state = four successive SplitMix64 outputs starting from key
//   draws = xoshiro256** (Blackman & Vigna), uniform in [0, 1) from the top 53 bits
//
// The code is self-contained (no <random> distributions, whose output differs
// between standard libraries). Gaussian draws use Box-Muller and the libm
// log/cos/sin/sqrt, so they are bit-identical on one platform; another libm
// may differ in the last ulp.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace chitin::control {

/// FNV-1a, 64 bit, continued from `hash` (start with kFnvOffset).
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t hash = kFnvOffset) {
  for (char c : text) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

/// The SplitMix64 output function (a bijective finaliser).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// One SplitMix64 step: advances `state` and returns the next output.
constexpr std::uint64_t splitMix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ull;
  return mix64(state);
}

/// The stream key of (experiment seed, channel path, purpose).
constexpr std::uint64_t streamKey(std::uint64_t seed, std::string_view path, std::string_view purpose) {
  const std::uint64_t h = fnv1a64(purpose, fnv1a64("#", fnv1a64(path)));
  return mix64(h ^ mix64(seed + 0x9E3779B97F4A7C15ull));
}

/// xoshiro256**: 256 bits of state, period 2^256 - 1, no allocation.
class Xoshiro256 {
 public:
  Xoshiro256() { seed(0); }
  explicit Xoshiro256(std::uint64_t key) { seed(key); }

  void seed(std::uint64_t key) {
    std::uint64_t sm = key;
    for (std::uint64_t& word : s_) word = splitMix64(sm);
    has_spare_ = false;
    spare_ = 0;
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), a multiple of 2^-53.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform in [-a, a).
  double symmetric(double a) { return a * (2.0 * uniform() - 1.0); }

  /// Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double phi = 6.283185307179586476925 * u2;
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4] = {0, 0, 0, 0};
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace chitin::control
