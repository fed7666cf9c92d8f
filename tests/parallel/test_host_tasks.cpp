// core/parallel/host_tasks.hpp: every task runs once, and a failure surfaces as the same exception for any
// thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/parallel/host_tasks.hpp"

namespace canyon {
namespace {

TEST(HostTasks, EveryTaskRunsOnce) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> runs(1000);
    run_tasks(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << i << " at " << threads << " threads";
  }
  run_tasks(0, 4, [](std::size_t) { FAIL() << "no task expected"; });
}

TEST(HostTasks, TheLowestFailingTaskIsRethrown) {
  for (int threads : {1, 2, 4}) {
    try {
      run_tasks(64, threads, [](std::size_t i) {
        if (i % 10 == 7) throw std::runtime_error("task " + std::to_string(i));
      });
      FAIL() << "expected an exception at " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 7") << threads << " threads";
    }
  }
}

TEST(HostTasks, BlocksCoverTheRangeInOrder) {
  for (std::size_t n : {0u, 1u, 7u, 64u, 1001u})
    for (std::size_t blocks : {1u, 2u, 3u, 16u}) {
      std::size_t next = 0;
      for (std::size_t b = 0; b < blocks; ++b) {
        const Block k = block(n, blocks, b);
        ASSERT_EQ(k.begin, next);
        ASSERT_LE(k.begin, k.end);
        ASSERT_LE(k.end - k.begin, n / blocks + 1);
        next = k.end;
      }
      ASSERT_EQ(next, n);
    }
}

}  // namespace
}  // namespace canyon
