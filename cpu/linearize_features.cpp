#include "cpu/linearize_features.hpp"

#include <cstdint>

#include "cpu/fixed_chunk_reduce.hpp"

namespace canyon::cpu {

void match_features(const FeatureMatcher& matcher, const SweepPose& pose, std::vector<FeatureFactor>& factors,
                    int threads) {
  const int64_t n = int64_t(matcher.size());
  factors.resize(std::size_t(n));
  // Each feature's search costs about the same, and every slot is written by exactly one thread.
#pragma omp parallel for num_threads(threads) schedule(static, 64)
  for (int64_t i = 0; i < n; ++i) factors[std::size_t(i)] = matcher.match(std::size_t(i), pose);
}

LinearSystem6 linearize_features(const std::vector<FeatureFactor>& factors, const SweepPose& pose,
                                 const FeatureCost& cost, int threads) {
  return fixed_chunk_reduce(int64_t(factors.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    accumulate_feature_factor(pose, factors[std::size_t(i)], cost, acc);
  });
}

}  // namespace canyon::cpu
