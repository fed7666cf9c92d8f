#include "core/backend/backend.hpp"

#include <algorithm>

#include "core/parallel/host_tasks.hpp"

namespace canyon {
namespace {

// Features a task matches: each search costs about the same, and every slot is written by one task.
constexpr std::size_t kMatchBlock = 64;
// Factors a partial sum holds. Chunk boundaries depend only on the factor count, and the chunk sums are added
// in chunk order, so H and b are the same bits for any thread count.
constexpr std::size_t kReduceChunk = 256;

}  // namespace

void Backend::match_features(const FeatureMatcher& matcher, const SweepPose& pose, std::vector<FeatureFactor>& factors) {
  const std::size_t n = matcher.size();
  factors.resize(n);
  run_tasks((n + kMatchBlock - 1) / kMatchBlock, host_threads(), [&](std::size_t b) {
    const std::size_t end = std::min(n, (b + 1) * kMatchBlock);
    for (std::size_t i = b * kMatchBlock; i < end; ++i) factors[i] = matcher.match(i, pose);
  });
}

LinearSystem6 Backend::linearize_features(const std::vector<FeatureFactor>& factors, const SweepPose& pose,
                                          const FeatureCost& cost) {
  const std::size_t n = factors.size(), chunks = (n + kReduceChunk - 1) / kReduceChunk;
  thread_local std::vector<LinearSystem6> partial;  // the calling thread's, kept from call to call
  std::vector<LinearSystem6>& sums = partial;
  sums.resize(chunks);
  run_tasks(chunks, host_threads(), [&](std::size_t c) {
    LinearSystem6 acc;
    clear(acc);
    const std::size_t end = std::min(n, (c + 1) * kReduceChunk);
    for (std::size_t i = c * kReduceChunk; i < end; ++i) accumulate_feature_factor(pose, factors[i], cost, acc);
    sums[c] = acc;
  });
  LinearSystem6 total;
  clear(total);
  for (const auto& s : sums) add_to(total, s);
  return total;
}

}  // namespace canyon
