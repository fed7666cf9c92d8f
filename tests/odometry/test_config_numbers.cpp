// Numbers in a JSON config that the parameter they name cannot hold are errors naming the key; a whole number
// written as 12.0 is still an integer. nlohmann's own conversion would cut 10.5 to 10, wrap 4294967297 to 1,
// and is undefined behaviour for 7.5e81 into an int (a libFuzzer finding of fuzz_config).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/odometry/params.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

// The message update_from_json throws for `text`, or "" when it reads it.
std::string error_for(const std::string& text) {
  OdometryParams params;
  try {
    update_from_json(params, nlohmann::json::parse(text), "config.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigNumbers, IntegersOutOfRangeOrWithAFractionAreRefused) {
  const std::string huge = error_for(R"({"neighbor_voxels": 7555555555555555555555555555555555555555555555555555})");
  EXPECT_NE(huge.find("config.json: 'neighbor_voxels' takes integers from -2147483648 to 2147483647"),
            std::string::npos) << huge;
  const std::string wraps = error_for(R"({"solver": {"max_iterations": 4294967297}})");
  EXPECT_NE(wraps.find("'solver.max_iterations' takes integers"), std::string::npos) << wraps;
  const std::string below = error_for(R"({"keyframes": {"window": -9223372036854775808}})");
  EXPECT_NE(below.find("'keyframes.window' takes integers"), std::string::npos) << below;
  const std::string fraction = error_for(R"({"covariance": {"k": 10.5}})");
  EXPECT_NE(fraction.find("'covariance.k' takes integers"), std::string::npos) << fraction;
}

TEST(ConfigNumbers, FloatsBeyondTheirRangeAreRefused) {
  const std::string scalar = error_for(R"({"voxel_resolution": 1e300})");
  EXPECT_NE(scalar.find("'voxel_resolution' takes numbers of magnitude up to 3.40282e+38, got 1e+300"),
            std::string::npos) << scalar;
  // A list of doubles holds any JSON number.
  EXPECT_EQ(error_for(R"({"recovery": {"yaw_offsets_deg": [10, 1e300]}})"), "");
}

TEST(ConfigNumbers, NumbersThatFitAreRead) {
  OdometryParams params;
  update_from_json(params, nlohmann::json::parse(R"({"covariance": {"k": 12.0}, "voxel_resolution": 2,
      "keyframes": {"window": 7}, "recovery": {"yaw_offsets_deg": [-20, 20.5]}})"), "config.json");
  EXPECT_EQ(params.covariance.k, 12);
  EXPECT_EQ(params.voxel_resolution, 2.0f);
  EXPECT_EQ(params.keyframes.window, 7);
  ASSERT_EQ(params.recovery.yaw_offsets_deg.size(), 2u);
  EXPECT_EQ(params.recovery.yaw_offsets_deg[1], 20.5);
  const std::string text = error_for(R"({"covariance": {"k": "ten"}})");
  EXPECT_NE(text.find("'covariance.k' has the wrong type (\"ten\")"), std::string::npos) << text;
}

}  // namespace
}  // namespace canyon
