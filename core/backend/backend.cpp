#include "core/backend/backend.hpp"

#include "core/types/error.hpp"

namespace canyon {
namespace {

[[noreturn]] void no_feature_methods(const Backend& backend) {
  throw BackendError("the " + backend.name() +
                     " backend does not run the feature-wise methods (loam, aloam, floam); use --backend cpu");
}

}  // namespace

void Backend::match_features(const FeatureMatcher&, const SweepPose&, std::vector<FeatureFactor>&) {
  no_feature_methods(*this);
}

LinearSystem6 Backend::linearize_features(const std::vector<FeatureFactor>&, const SweepPose&, const FeatureCost&) {
  no_feature_methods(*this);
}

}  // namespace canyon
