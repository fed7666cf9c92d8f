#pragma once
// The OpenMP loops of the feature-wise methods: one factor per feature point, then a fixed-chunk sum, so
// the result is bit-identical for any thread count.
#include <vector>

#include "core/backend/backend.hpp"

namespace canyon::cpu {

void match_features(const FeatureMatcher& matcher, const SweepPose& pose, std::vector<FeatureFactor>& factors,
                    int threads);
LinearSystem6 linearize_features(const std::vector<FeatureFactor>& factors, const SweepPose& pose,
                                 const FeatureCost& cost, int threads);

}  // namespace canyon::cpu
