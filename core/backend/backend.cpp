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

// Several lists cut into consecutive blocks of `block` items, numbered across the lists: first[l] is list
// l's first block, first.back() the total. One parallel region then covers every list.
template <typename Size>
std::vector<std::size_t> block_starts(std::size_t lists, std::size_t block, Size size) {
  std::vector<std::size_t> first(lists + 1, 0);
  for (std::size_t l = 0; l < lists; ++l) first[l + 1] = first[l] + (size(l) + block - 1) / block;
  return first;
}

// The list that block b belongs to.
std::size_t list_of(const std::vector<std::size_t>& first, std::size_t b) {
  return std::size_t(std::upper_bound(first.begin(), first.end(), b) - first.begin()) - 1;
}

}  // namespace

void Backend::match_features(const std::vector<const FeatureMatcher*>& matchers, const SweepPose& pose,
                             std::vector<std::vector<FeatureFactor>>& factors) {
  factors.resize(matchers.size());
  for (std::size_t m = 0; m < matchers.size(); ++m) factors[m].resize(matchers[m]->size());
  const std::vector<std::size_t> first =
      block_starts(matchers.size(), kMatchBlock, [&](std::size_t m) { return matchers[m]->size(); });
  run_tasks(first.back(), host_threads(), [&](std::size_t b) {
    const std::size_t m = list_of(first, b), begin = (b - first[m]) * kMatchBlock;
    const std::size_t end = std::min(matchers[m]->size(), begin + kMatchBlock);
    for (std::size_t i = begin; i < end; ++i) factors[m][i] = matchers[m]->match(i, pose);
  });
}

LinearSystem6 Backend::linearize_features(const std::vector<std::vector<FeatureFactor>>& factors,
                                          const SweepPose& pose, const FeatureCost& cost) {
  const std::vector<std::size_t> first =
      block_starts(factors.size(), kReduceChunk, [&](std::size_t l) { return factors[l].size(); });
  thread_local std::vector<LinearSystem6> partial;  // the calling thread's, kept from call to call
  std::vector<LinearSystem6>& sums = partial;
  sums.resize(first.back());
  run_tasks(first.back(), host_threads(), [&](std::size_t c) {
    const std::size_t l = list_of(first, c), begin = (c - first[l]) * kReduceChunk;
    const std::vector<FeatureFactor>& list = factors[l];
    const std::size_t end = std::min(list.size(), begin + kReduceChunk);
    LinearSystem6 acc;
    clear(acc);
    for (std::size_t i = begin; i < end; ++i) accumulate_feature_factor(pose, list[i], cost, acc);
    sums[c] = acc;
  });
  LinearSystem6 total;
  clear(total);
  for (std::size_t l = 0; l < factors.size(); ++l) {
    LinearSystem6 list_total;
    clear(list_total);
    for (std::size_t c = first[l]; c < first[l + 1]; ++c) add_to(list_total, sums[c]);
    add_to(total, list_total);
  }
  return total;
}

}  // namespace canyon
