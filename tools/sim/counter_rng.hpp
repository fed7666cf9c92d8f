#pragma once
// Random numbers that depend only on what they are for, never on the order of drawing or the thread
// that draws them: a value is a hash of a key built from (seed, purpose, indices...). This is what makes
// a simulation byte-identical for any thread count.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

namespace canyon::sim {

// SplitMix64's finaliser: a bijection on 64 bits with full avalanche, so neighbouring counters give
// unrelated outputs.
constexpr uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// One key from several parts, order-sensitive: hash_key({seed, purpose, frame, laser}).
inline uint64_t hash_key(std::initializer_list<uint64_t> parts) {
  uint64_t h = 0x243F6A8885A308D3ull;  // pi's fraction, an arbitrary non-zero start
  for (const uint64_t p : parts) h = mix64(h ^ p);
  return h;
}

// Uniform in [0, 1) from the top 53 bits.
inline double unit_uniform(uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

// Two independent standard normals for `key`: the cosine and sine branches of Box-Muller on two uniforms
// derived from it.
inline std::pair<double, double> standard_normal_pair(uint64_t key) {
  const double u1 = 1.0 - unit_uniform(mix64(key ^ 0x1ull));  // (0, 1]: log stays finite
  const double u2 = unit_uniform(mix64(key ^ 0x2ull));
  const double r = std::sqrt(-2.0 * std::log(u1));
  return {r * std::cos(2.0 * M_PI * u2), r * std::sin(2.0 * M_PI * u2)};
}

inline double standard_normal(uint64_t key) { return standard_normal_pair(key).first; }

// A standard normal conditioned on |x| <= limit, by resampling with the attempt number in the key.
inline double truncated_normal(uint64_t key, double limit) {
  for (uint64_t attempt = 0;; ++attempt) {
    const double x = standard_normal(mix64(key + attempt));
    if (std::abs(x) <= limit) return x;
  }
}

// A sequential stream for single-threaded generation (scene layout, routes): SplitMix64 itself.
class Random {
 public:
  explicit Random(uint64_t key) : state_(key) {}

  uint64_t next() { return mix64(state_++); }
  double uniform() { return unit_uniform(next()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + int(uniform() * double(hi - lo + 1)); }
  bool chance(double p) { return uniform() < p; }

 private:
  uint64_t state_;
};

}  // namespace canyon::sim
