// Failures on the GPU are errors, not crashes: a capped memory pool runs out with a BackendError and the
// backend stays usable; bad inputs are refused like the CPU backend refuses them.
#include <cuda_runtime.h>
#include <gtest/gtest.h>

#include "core/math/se3.hpp"
#include "core/types/error.hpp"
#include "cpu/cpu_backend.hpp"
#include "tools/backends/backend_factory.hpp"
#include "tests/cuda/cuda_test_support.hpp"

namespace canyon {
namespace {

Rigidf identity() { return to_rigidf(Eigen::Isometry3d::Identity()); }

PointCloud small_cloud() {
  PointCloud c = test::lattice_with_duplicates();
  c.points.resize(2000);
  return c;
}

void run_pipeline(Backend& backend, const PointCloud& cloud) {
  auto down = backend.downsample(*backend.upload(cloud), DownsampleParams{0.25f, 0.0f, 1e9f});
  backend.estimate_covariances(*down, CovarianceParams{});
  const auto map = backend.build_target({{down.get(), identity()}}, TargetParams{TargetKind::kVoxelMap, 1.0f});
  backend.linearize(*map, *down, identity(), CorrespondenceParams{});
}

TEST(CudaMemory, ACappedPoolRunsOutWithABackendError) {
  CANYON_REQUIRE_GPU();
  const std::size_t cap = std::size_t(1) << 20;
  cuda::CudaBackend gpu(0, cap);
  // The first run leaves the backend's own scratch (the reduction's partials) allocated.
  run_pipeline(gpu, small_cloud());
  const std::size_t idle = gpu.device_bytes_in_use();

  PointCloud big;
  big.points.assign(200000, Vec3f{1.0f, 2.0f, 3.0f});
  try {
    gpu.upload(big);
    FAIL() << "a 2.4 MB upload fit a 1 MB pool";
  } catch (const BackendError& e) {
    EXPECT_NE(std::string(e.what()).find("out of device memory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(gpu.device_bytes_in_use(), idle);

  // Fits the upload, not the stages after it: the error comes from inside the pipeline.
  PointCloud mid = test::parity_scans()[0].cloud;
  mid.points.resize(std::min<std::size_t>(mid.size(), 40000));
  EXPECT_THROW(run_pipeline(gpu, mid), BackendError);
  EXPECT_EQ(gpu.device_bytes_in_use(), idle);

  // Still usable.
  EXPECT_NO_THROW(run_pipeline(gpu, small_cloud()));
  EXPECT_EQ(gpu.device_bytes_in_use(), idle);
}

TEST(CudaMemory, BadInputsAreRefusedLikeTheCpuRefusesThem) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  PointCloud few;
  few.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  auto a = cpu.upload(few);
  auto b = gpu.upload(few);
  EXPECT_THROW(cpu.estimate_covariances(*a, CovarianceParams{}), InputError);
  EXPECT_THROW(gpu.estimate_covariances(*b, CovarianceParams{}), InputError);
  auto lattice = gpu.upload(test::lattice_with_duplicates());
  EXPECT_THROW(gpu.estimate_covariances(*lattice, CovarianceParams{33, CovarianceRegularization::kPlane}),
               InputError);
  // A cloud of one backend handed to another.
  EXPECT_THROW(gpu.downsample(*a, DownsampleParams{}), BackendError);
  cuda::CudaBackend other(0, 0);
  EXPECT_THROW(other.downsample(*b, DownsampleParams{}), BackendError);
  // A voxel map needs covariances.
  EXPECT_THROW(gpu.build_target({{lattice.get(), identity()}}, TargetParams{TargetKind::kVoxelMap, 1.0f}),
               BackendError);
}

TEST(CudaMemory, TheFactorySelectsTheGpu) {
  CANYON_REQUIRE_GPU();
  EXPECT_EQ(make_backend(BackendKind::kCuda)->name(), "cuda");
  EXPECT_EQ(make_backend(BackendKind::kAuto)->name(), "cuda");
  EXPECT_THROW(cuda::make_cuda_backend(1 << 20), BackendError);
}

// --device N: one backend per GPU; an index past the host's last GPU is an error that says how many it has.
TEST(CudaMemory, TheFactoryTakesTheDeviceIndex) {
  CANYON_REQUIRE_GPU();
  int count = 0;
  ASSERT_EQ(cudaGetDeviceCount(&count), cudaSuccess);
  for (int d = 0; d < count; ++d) {
    auto backend = make_backend(BackendKind::kCuda, 2, d);
    run_pipeline(*backend, small_cloud());
  }
  try {
    make_backend(BackendKind::kCuda, 2, count);
    ADD_FAILURE() << "device " << count << " of " << count << " was accepted";
  } catch (const BackendError& e) {
    EXPECT_NE(std::string(e.what()).find("there is no GPU " + std::to_string(count) + " (" + std::to_string(count) +
                                         " found)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace canyon
