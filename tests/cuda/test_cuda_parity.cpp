// The CUDA backend against the CPU backend on the same inputs, stage by stage: downsampled voxels,
// neighbour lists, covariances, voxel maps, and H, b and the error at a pose away from the optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/math/distance.hpp"
#include "core/math/gicp_factor.hpp"
#include "core/math/ndt_factor.hpp"
#include "core/math/se3.hpp"
#include "core/math/voxel_key.hpp"
#include "core/odometry/deskew.hpp"
#include "core/registration/euler_chart.hpp"
#include "cpu/cpu_backend.hpp"
#include "cpu/cpu_types.hpp"
#include "core/search/kdtree.hpp"
#include "tests/cuda/cuda_test_support.hpp"

namespace canyon {
namespace {

using test::NamedScan;

const DownsampleParams kOdometryDownsample{0.25f, 0.5f, 120.0f};

Eigen::Isometry3d pose_off_optimum() {
  Vector6d xi;
  xi << 0.02, -0.015, 0.03, 0.25, -0.2, 0.05;
  return se3_exp(xi);
}

TEST(CudaParity, DownsampledVoxelsMatchTheCpu) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  const DownsampleParams cases[] = {kOdometryDownsample, {0.1f, 0.0f, 1e9f}, {1.0f, 2.0f, 40.0f}, {0.0f, 1.0f, 50.0f}};
  for (const NamedScan& scan : test::parity_scans()) {
    for (const DownsampleParams& p : cases) {
      const PointCloud a = cpu.download(*cpu.downsample(*cpu.upload(scan.cloud), p));
      const PointCloud b = gpu.download(*gpu.downsample(*gpu.upload(scan.cloud), p));
      // Both lists are in voxel-key order, so equal counts and nearby centroids mean the same voxel set.
      ASSERT_EQ(a.size(), b.size()) << scan.name << " leaf " << p.leaf;
      double worst = 0.0;
      std::size_t identical = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const Vec3f d = b.points[i] - a.points[i];
        worst = std::max({worst, double(std::fabs(d.x)), double(std::fabs(d.y)), double(std::fabs(d.z))});
        identical += std::memcmp(&a.points[i], &b.points[i], sizeof(Vec3f)) == 0 ? 1 : 0;
      }
      EXPECT_LE(worst, 1e-5) << scan.name << " leaf " << p.leaf;
      std::printf("%-20s leaf %.2f: %6zu points from %6zu, max centroid difference %.2g m, %zu bit-identical\n",
                  scan.name.c_str(), p.leaf, a.size(), scan.cloud.size(), worst, identical);
    }
  }
}

TEST(CudaParity, DeskewedSweepsMatchTheCpuBitForBit) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  Vector6d xi;
  xi << 0.01, -0.02, 0.12, 1.2, 0.1, 0.02;  // a 10 Hz sweep turning 7 deg while driving 12 m/s
  const Eigen::Isometry3d motion = se3_exp(xi);
  for (const NamedScan& scan : test::parity_scans()) {
    PointCloud sweep = scan.cloud;
    if (!sweep.has_time()) {
      for (std::size_t i = 0; i < sweep.size(); ++i) sweep.time.push_back(0.1f * float(i) / float(sweep.size()));
    }
    sweep.time[sweep.size() / 3] = std::numeric_limits<float>::quiet_NaN();  // left where it is
    sweep.time[sweep.size() / 2] = 1e30f;
    const DeskewTable table = deskew_table(sweep, motion, 0.1, 0.05, 4);
    ASSERT_EQ(table.poses.size(), std::size_t(kDeskewSteps + 1)) << scan.name;
    const PointCloud a = cpu.download(*cpu.deskew(*cpu.upload_sweep(sweep), table));
    const PointCloud b = gpu.download(*gpu.deskew(*gpu.upload_sweep(sweep), table));
    ASSERT_EQ(a.size(), sweep.size()) << scan.name;
    ASSERT_EQ(b.size(), sweep.size()) << scan.name;
    std::size_t identical = 0, moved = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      identical += std::memcmp(&a.points[i], &b.points[i], sizeof(Vec3f)) == 0 ? 1 : 0;
      moved += std::memcmp(&a.points[i], &sweep.points[i], sizeof(Vec3f)) != 0 ? 1 : 0;
    }
    EXPECT_EQ(identical, a.size()) << scan.name;
    EXPECT_GT(moved, a.size() * 9 / 10) << scan.name;  // the comparison is of moved points
    EXPECT_EQ(std::memcmp(&b.points[sweep.size() / 3], &sweep.points[sweep.size() / 3], sizeof(Vec3f)), 0);
    std::printf("%-20s %6zu points deskewed, %zu bit-identical\n", scan.name.c_str(), a.size(), identical);

    // The odometry's target: the deskewed sweep downsampled (each voxel at its points' mean time), its
    // covariances, then deskewed again with a newer motion.
    auto cpu_cloud = cpu.downsample(*cpu.deskew(*cpu.upload_sweep(sweep), table), kOdometryDownsample);
    auto gpu_cloud = gpu.downsample(*gpu.deskew(*gpu.upload_sweep(sweep), table), kOdometryDownsample);
    cpu.estimate_covariances(*cpu_cloud, {10, CovarianceRegularization::kPlane});
    gpu.estimate_covariances(*gpu_cloud, {10, CovarianceRegularization::kPlane});
    const PointCloud da = cpu.download(*cpu_cloud);
    const PointCloud db = gpu.download(*gpu_cloud);
    ASSERT_EQ(da.size(), db.size()) << scan.name;
    ASSERT_EQ(da.time.size(), da.size()) << scan.name;
    ASSERT_EQ(db.time.size(), db.size()) << scan.name;
    EXPECT_EQ(std::memcmp(da.time.data(), db.time.data(), da.size() * sizeof(float)), 0) << scan.name;
    xi(5) += 0.01;
    const DeskewTable again = redeskew_table(table.window, motion, 0.1, se3_exp(xi), 0.1, 0.05, 4);
    const PointCloud ra = cpu.download(*cpu.deskew(*cpu_cloud, again));
    const PointCloud rb = gpu.download(*gpu.deskew(*gpu_cloud, again));
    ASSERT_EQ(rb.covariances.size(), ra.size()) << scan.name;
    EXPECT_EQ(std::memcmp(ra.points.data(), rb.points.data(), ra.size() * sizeof(Vec3f)), 0) << scan.name;
    EXPECT_EQ(std::memcmp(ra.covariances.data(), rb.covariances.data(), ra.size() * sizeof(Sym3f)), 0) << scan.name;
    EXPECT_EQ(std::memcmp(ra.time.data(), rb.time.data(), ra.size() * sizeof(float)), 0) << scan.name;
    EXPECT_NE(std::memcmp(ra.points.data(), da.points.data(), ra.size() * sizeof(Vec3f)), 0) << scan.name;
    xi(5) -= 0.01;
    std::printf("%-20s %6zu voxels: mean times, deskewed again with covariances, bit-identical\n", scan.name.c_str(),
                ra.size());
  }
}

// The k best by (distance, index), by brute force: the referee when the two backends disagree.
std::vector<uint32_t> brute_force_knn(const PointCloud& cloud, Vec3f q, int k) {
  std::vector<std::pair<float, uint32_t>> all;
  for (uint32_t j = 0; j < cloud.size(); ++j) all.push_back({squared_distance(q, cloud.points[j]), j});
  std::partial_sort(all.begin(), all.begin() + k, all.end(), [](const auto& a, const auto& b) {
    return neighbor_before(a.first, a.second, b.first, b.second);
  });
  std::vector<uint32_t> out;
  for (int j = 0; j < k; ++j) out.push_back(all[j].second);
  return out;
}

void expect_same_neighbors(cuda::CudaBackend& gpu, const PointCloud& cloud, const BackendCloud& on_gpu, int k,
                           const std::string& what) {
  const std::vector<uint32_t> got = gpu.knn(on_gpu, k);
  ASSERT_EQ(got.size(), cloud.size() * std::size_t(k));
  const KdTree tree(cloud.points);
  std::vector<uint32_t> idx(k);
  std::vector<float> dist(k);
  std::size_t mismatches = 0, gpu_right = 0, cpu_right = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    tree.knn(cloud.points[i], k, idx.data(), dist.data());
    if (std::equal(idx.begin(), idx.end(), got.begin() + i * k)) continue;
    ++mismatches;
    const std::vector<uint32_t> truth = brute_force_knn(cloud, cloud.points[i], k);
    gpu_right += std::equal(truth.begin(), truth.end(), got.begin() + i * k) ? 1 : 0;
    cpu_right += truth == idx ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0u) << what << " k " << k << ": brute force sides with the GPU " << gpu_right
                            << " times and with the CPU " << cpu_right << " times";
  std::printf("%-34s k %2d: %6zu points, %zu neighbour lists differ\n", what.c_str(), k, cloud.size(), mismatches);
}

TEST(CudaParity, NeighbourListsMatchTheCpuKdTree) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  for (const NamedScan& scan : test::parity_scans()) {
    const PointCloud down = cpu.download(*cpu.downsample(*cpu.upload(scan.cloud), kOdometryDownsample));
    const auto downsampled_on_gpu = gpu.downsample(*gpu.upload(scan.cloud), kOdometryDownsample);
    const auto uploaded = gpu.upload(down);
    for (int k : {3, 10, 20, 32}) {
      expect_same_neighbors(gpu, down, *downsampled_on_gpu, k, scan.name + " (downsampled)");
    }
    expect_same_neighbors(gpu, down, *uploaded, 10, scan.name + " (uploaded)");
  }
  const PointCloud lattice = test::lattice_with_duplicates();
  const auto on_gpu = gpu.upload(lattice);
  for (int k : {3, 10, 27}) expect_same_neighbors(gpu, lattice, *on_gpu, k, "lattice with duplicates");
}

TEST(CudaParity, CovariancesMatchTheCpu) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  for (const NamedScan& scan : test::parity_scans()) {
    for (auto mode : {CovarianceRegularization::kPlane, CovarianceRegularization::kMinEigenvalue,
                      CovarianceRegularization::kNone}) {
      const CovarianceParams params{10, mode};
      auto a = cpu.downsample(*cpu.upload(scan.cloud), kOdometryDownsample);
      auto b = gpu.downsample(*gpu.upload(scan.cloud), kOdometryDownsample);
      cpu.estimate_covariances(*a, params);
      gpu.estimate_covariances(*b, params);
      const PointCloud ca = cpu.download(*a), cb = gpu.download(*b);
      ASSERT_EQ(ca.covariances.size(), cb.covariances.size());
      double worst = 0.0;
      std::size_t identical = 0;
      for (std::size_t i = 0; i < ca.size(); ++i) {
        worst = std::max(worst, test::relative_frobenius(cb.covariances[i], ca.covariances[i]));
        identical += std::memcmp(&ca.covariances[i], &cb.covariances[i], sizeof(Sym3f)) == 0 ? 1 : 0;
      }
      EXPECT_LE(worst, 1e-4) << scan.name << " mode " << int(mode);
      std::printf("%-20s mode %d: %6zu covariances, max relative difference %.2g, %zu bit-identical\n",
                  scan.name.c_str(), int(mode), ca.size(), worst, identical);
    }
  }
}

TEST(CudaParity, VoxelMapsMatchTheCpu) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  const std::vector<NamedScan> scans = test::parity_scans();
  std::vector<std::unique_ptr<BackendCloud>> on_cpu, on_gpu;
  for (const NamedScan& scan : scans) {
    on_cpu.push_back(cpu.downsample(*cpu.upload(scan.cloud), kOdometryDownsample));
    on_gpu.push_back(gpu.downsample(*gpu.upload(scan.cloud), kOdometryDownsample));
    cpu.estimate_covariances(*on_cpu.back(), CovarianceParams{});
    gpu.estimate_covariances(*on_gpu.back(), CovarianceParams{});
  }
  // One part, and two parts moved into one frame (a local map).
  const Rigidf identity = to_rigidf(Eigen::Isometry3d::Identity());
  const Rigidf moved = to_rigidf(pose_off_optimum());
  for (float resolution : {1.0f, 0.5f, 2.0f}) {
    for (int parts : {1, 2}) {
      std::vector<TargetPart> pa{{on_cpu[0].get(), identity}}, pb{{on_gpu[0].get(), identity}};
      if (parts == 2) {
        pa.push_back({on_cpu[1].get(), moved});
        pb.push_back({on_gpu[1].get(), moved});
      }
      for (const TargetKind kind : {TargetKind::kVoxelMap, TargetKind::kNdtVoxelMap}) {
        const TargetParams params{kind, resolution};
        const auto ta = cpu.build_target(pa, params);
        const auto tb = gpu.build_target(pb, params);
        const cpu::GaussianVoxelMap& a = dynamic_cast<const cpu::CpuVoxelMapTarget&>(*ta).map;
        const cuda::VoxelMapContents b = gpu.download_voxel_map(*tb);
        ASSERT_EQ(tb->size(), a.size());
        ASSERT_EQ(b.keys, a.keys);
        ASSERT_EQ(b.counts, a.counts);
        double worst_mean = 0.0, worst_cov = 0.0;
        std::size_t identical = 0;
        for (std::size_t v = 0; v < a.size(); ++v) {
          const Vec3f d = b.means[v] - a.means[v];
          worst_mean = std::max({worst_mean, double(std::fabs(d.x)), double(std::fabs(d.y)), double(std::fabs(d.z))});
          const bool zero = a.covariances[v].xx == 0 && b.covariances[v].xx == 0;  // an NDT voxel the score skips
          if (!zero) worst_cov = std::max(worst_cov, test::relative_frobenius(b.covariances[v], a.covariances[v]));
          identical += std::memcmp(&a.means[v], &b.means[v], sizeof(Vec3f)) == 0 &&
                       std::memcmp(&a.covariances[v], &b.covariances[v], sizeof(Sym3f)) == 0;
        }
        EXPECT_LE(worst_mean, 1e-5);
        EXPECT_LE(worst_cov, 1e-4);
        std::printf("%s map %.1f m, %d part(s): %6zu voxels (%zu bit-identical), max mean difference %.2g m, "
                    "covariance %.2g\n",
                    kind == TargetKind::kVoxelMap ? "VGICP" : "NDT  ", resolution, parts, a.size(), identical,
                    worst_mean, worst_cov);
      }
    }
  }
}

// Sum over source points of |b_i|, each point's b from the same core functions the backends call.
// `pairs` counts the correspondences found without the backends' pruning of out-of-reach voxels.
Vector6d sum_abs_b(const TargetKind kind, const BackendTarget& cpu_target, const PointCloud& source,
                   const Rigidf& T, const CorrespondenceParams& params, uint32_t& pairs) {
  pairs = 0;
  Vector6d sum = Vector6d::Zero();
  const float max_sq = params.max_distance * params.max_distance;
  for (std::size_t i = 0; i < source.size(); ++i) {
    LinearSystem6 one;
    clear(one);
    const Vec3f p = source.points[i];
    if (kind != TargetKind::kKdTree) {
      const cpu::GaussianVoxelMap& map = dynamic_cast<const cpu::CpuVoxelMapTarget&>(cpu_target).map;
      const VoxelSearch search = voxel_search(params, map.resolution);
      const VoxelCoord c = voxel_coord(apply(T, p), 1.0f / map.resolution);
      for (int o = 0; o < search.offsets.count; ++o) {
        const int64_t v = map.find(voxel_key(c + search.offsets.offset[o]));
        if (v < 0 || !(squared_norm(apply(T, p) - map.means[v]) <= search.max_squared_distance)) continue;
        if (params.factor == FactorKind::kNdt) {
          accumulate_ndt_factor(apply(T, p), ndt_point_derivatives(params.ndt_derivatives, p, true), map.means[v],
                                map.covariances[v], params.ndt_constants, true, one);
        } else {
          accumulate_gicp_factor(T, p, source.covariances[i], map.means[v], map.covariances[v], params.kernel, one);
        }
      }
    } else {
      const auto& kd = dynamic_cast<const cpu::CpuKdTreeTarget&>(cpu_target);
      uint32_t j;
      float d2;
      if (kd.tree->nearest(apply(T, p), max_sq, j, d2)) {
        if (params.factor == FactorKind::kGicp) {
          accumulate_gicp_factor(T, p, source.covariances[i], kd.cloud->points[j], kd.cloud->covariances[j],
                                 params.kernel, one);
        } else {
          accumulate_point_to_point_factor(T, p, kd.cloud->points[j], params.kernel, one);
        }
      }
    }
    for (int a = 0; a < 6; ++a) sum[a] += std::fabs(one.b[a]);
    pairs += one.inliers;
  }
  return sum;
}

struct LinearizeCase {
  const char* name;
  TargetKind target;
  FactorKind factor;
  int neighbor_voxels;
  RobustKernel kernel;
  NdtSearch ndt_search = NdtSearch::kDirect7;
};

TEST(CudaParity, LinearSystemsMatchTheCpuAwayFromTheOptimum) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  const std::vector<NamedScan> scans = test::parity_scans();
  const LinearizeCase cases[] = {
      {"vgicp 1 voxel", TargetKind::kVoxelMap, FactorKind::kGicp, 1, {}},
      {"vgicp 7 voxels", TargetKind::kVoxelMap, FactorKind::kGicp, 7, {}},
      {"vgicp 27 voxels", TargetKind::kVoxelMap, FactorKind::kGicp, 27, {}},
      {"vgicp 7 voxels, huber", TargetKind::kVoxelMap, FactorKind::kGicp, 7, {RobustKernelType::kHuber, 1.0f}},
      {"gicp, geman-mcclure", TargetKind::kKdTree, FactorKind::kGicp, 1, {RobustKernelType::kGemanMcClure, 1.0f}},
      {"gicp", TargetKind::kKdTree, FactorKind::kGicp, 1, {}},
      {"icp", TargetKind::kKdTree, FactorKind::kPointToPoint, 1, {}},
      {"ndt kdtree", TargetKind::kNdtVoxelMap, FactorKind::kNdt, 1, {}, NdtSearch::kKdTree},
      {"ndt direct26", TargetKind::kNdtVoxelMap, FactorKind::kNdt, 1, {}, NdtSearch::kDirect26},
      {"ndt direct7", TargetKind::kNdtVoxelMap, FactorKind::kNdt, 1, {}, NdtSearch::kDirect7},
      {"ndt direct1", TargetKind::kNdtVoxelMap, FactorKind::kNdt, 1, {}, NdtSearch::kDirect1},
  };
  // Pairs: each synthetic sweep against the other, and the real pair.
  for (std::size_t t = 0; t + 1 < scans.size(); t += 2) {
    auto tc = cpu.downsample(*cpu.upload(scans[t].cloud), kOdometryDownsample);
    auto sc = cpu.downsample(*cpu.upload(scans[t + 1].cloud), kOdometryDownsample);
    auto tg = gpu.downsample(*gpu.upload(scans[t].cloud), kOdometryDownsample);
    auto sg = gpu.downsample(*gpu.upload(scans[t + 1].cloud), kOdometryDownsample);
    for (BackendCloud* c : {tc.get(), sc.get()}) cpu.estimate_covariances(*c, CovarianceParams{});
    for (BackendCloud* c : {tg.get(), sg.get()}) gpu.estimate_covariances(*c, CovarianceParams{});
    const PointCloud source = cpu.download(*sc);
    const Rigidf T = to_rigidf(pose_off_optimum());
    for (const LinearizeCase& lc : cases) {
      const TargetParams tp{lc.target, 1.0f};
      const auto target_cpu = cpu.build_target({{tc.get(), to_rigidf(Eigen::Isometry3d::Identity())}}, tp);
      const auto target_gpu = gpu.build_target({{tg.get(), to_rigidf(Eigen::Isometry3d::Identity())}}, tp);
      CorrespondenceParams cp;
      cp.factor = lc.factor;
      cp.neighbor_voxels = lc.neighbor_voxels;
      cp.kernel = lc.kernel;
      cp.ndt_search = lc.ndt_search;
      cp.ndt_constants = ndt_score_constants(0.55, 1.0);
      cp.ndt_derivatives = euler_derivatives(euler_coordinates(pose_off_optimum()));
      const LinearSystem6 a = cpu.linearize(*target_cpu, *sc, T, cp);
      const LinearSystem6 b = gpu.linearize(*target_gpu, *sg, T, cp);
      EXPECT_EQ(a.inliers, b.inliers) << scans[t].name << " " << lc.name;
      double dh = 0.0, nh = 0.0;
      for (int i = 0; i < 21; ++i) {
        dh += (a.H[i] - b.H[i]) * (a.H[i] - b.H[i]);
        nh += a.H[i] * a.H[i];
      }
      const double h_rel = std::sqrt(dh / nh);
      uint32_t reference_pairs = 0;
      const Vector6d abs_b = sum_abs_b(lc.target, *target_cpu, source, T, cp, reference_pairs);
      EXPECT_EQ(a.inliers, reference_pairs) << scans[t].name << " " << lc.name;
      double b_rel = 0.0;
      for (int i = 0; i < 6; ++i) b_rel = std::max(b_rel, std::fabs(a.b[i] - b.b[i]) / abs_b[i]);
      const double e_rel = std::fabs(a.error - b.error) / std::fabs(a.error);
      EXPECT_LE(h_rel, 1e-4) << scans[t].name << " " << lc.name;
      EXPECT_LE(b_rel, 1e-4) << scans[t].name << " " << lc.name;
      EXPECT_LE(e_rel, 1e-4) << scans[t].name << " " << lc.name;
      EXPECT_GT(a.inliers, 100u);
      std::printf("%-20s %-22s: %6u inliers, H %.2g, b %.2g of sum |b_i|, error %.2g\n", scans[t].name.c_str(),
                  lc.name, a.inliers, h_rel, b_rel, e_rel);
    }
  }
}

}  // namespace
}  // namespace canyon
