// Built instead of test_ndt_against_pcl.cpp when CMake finds no PCL: the comparison skips with the reason.
#include <gtest/gtest.h>

TEST(NdtAgainstPcl, SamePoseAndScoreAsPclUnderItsOwnRule) {
  GTEST_SKIP() << "PCL 1.13 was not found when canyon was configured (tools/scripts/install_deps.sh --bench "
                  "installs libpcl-dev)";
}
