#pragma once
// The seam between the pipeline and the hardware. A backend owns memory and parallel loops and nothing
// else: every formula it evaluates comes from core/math, and every decision (what to downsample, when to
// stop iterating, which frames become keyframes) is made by the pipeline in core/.
//
// Data a backend produces stays in that backend (device memory for CUDA) until download() is called, so a
// frame's points, covariances and voxel map cross the bus once, and each Gauss-Newton iteration brings back
// only the 6x6 system.
#include <memory>
#include <string>
#include <vector>

#include "core/math/covariance.hpp"
#include "core/math/deskew_point.hpp"
#include "core/math/feature_factor.hpp"
#include "core/math/linear_system.hpp"
#include "core/math/ndt_factor.hpp"
#include "core/math/ndt_voxel.hpp"
#include "core/math/rigid.hpp"
#include "core/math/robust_kernel.hpp"
#include "core/math/voxel_search.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon {

// A cloud resident in a backend: positions, covariances once estimated, and a sweep's point times.
class BackendCloud {
 public:
  virtual ~BackendCloud() = default;
  virtual std::size_t size() const = 0;
  virtual bool has_covariances() const = 0;
};

// A registration target built from one or more clouds: a k-d tree (G-ICP, ICP), a Gaussian voxel map
// (VGICP) or an NDT voxel map.
class BackendTarget {
 public:
  virtual ~BackendTarget() = default;
  virtual std::size_t size() const = 0;  // points (k-d tree) or voxels (voxel map)
};

struct DownsampleParams {
  float leaf = 0.25f;       // voxel edge in metres; <= 0 keeps every point
  float min_range = 0.0f;   // points at a range <= min_range are dropped (so (0,0,0) always is)
  float max_range = 1e9f;   // and points beyond max_range
};

// A sweep's motion as deskew() applies it: poses at kDeskewSteps + 1 instants evenly spaced over `window`
// (core/math/deskew_point.hpp). Built by core/odometry/deskew.hpp.
struct DeskewTable {
  std::vector<Rigidf> poses;
  DeskewWindow window;
};

struct CovarianceParams {
  int k = 10;
  CovarianceRegularization regularization = CovarianceRegularization::kPlane;
};

enum class TargetKind {
  kKdTree,       // the points themselves, searched for the nearest one
  kVoxelMap,     // per voxel the mean of the points and the mean of their covariances (VGICP)
  kNdtVoxelMap,  // per voxel the mean and inverse sample covariance of the points (NDT)
};

struct TargetParams {
  TargetKind kind = TargetKind::kKdTree;
  float voxel_resolution = 1.0f;  // voxel maps
  NdtVoxelParams ndt;             // kNdtVoxelMap
};

// What a correspondence contributes: core/math/gicp_factor.hpp or core/math/ndt_factor.hpp.
enum class FactorKind { kGicp, kPointToPoint, kNdt };

struct CorrespondenceParams {
  FactorKind factor = FactorKind::kGicp;
  float max_distance = 1.0f;  // k-d tree targets: nearest neighbours further than this are ignored
  int neighbor_voxels = 1;    // VGICP: 1, 7 or 27 voxels around each transformed point
  RobustKernel kernel;
  // NDT: which voxels a point scores against, the score's constants, and the chart's derivatives at the
  // pose being linearised (set by the NDT solver for each evaluation).
  NdtSearch ndt_search = NdtSearch::kDirect7;
  NdtScoreConstants ndt_constants;
  EulerDerivatives ndt_derivatives;
  bool ndt_hessian = true;  // false: error and b only (the line search's trials)
};

// The voxels a point of `params` pairs with in a voxel map of `resolution`.
inline VoxelSearch voxel_search(const CorrespondenceParams& params, float resolution) {
  return params.factor == FactorKind::kNdt ? ndt_voxel_search(params.ndt_search, resolution)
                                           : neighbor_voxel_search(params.neighbor_voxels);
}

// One part of a target: a cloud and the transform that takes it into the target's frame.
struct TargetPart {
  const BackendCloud* cloud;
  Rigidf T_target_part;
};

// The feature-wise methods (LOAM family) pair each feature point with a line or a plane of a reference
// (core/features/feature_matchers.hpp); the search is core's, the loop over points the backend's.
class FeatureMatcher {
 public:
  virtual ~FeatureMatcher() = default;
  virtual std::size_t size() const = 0;
  // Feature i's factor with the reference at `pose`; kNone when it has none. Called concurrently.
  virtual FeatureFactor match(std::size_t i, const SweepPose& pose) const = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;

  virtual std::unique_ptr<BackendCloud> upload(const PointCloud& cloud) = 0;
  // A raw sweep: positions and the per-point times deskew() reads (a cloud without times gets none).
  virtual std::unique_ptr<BackendCloud> upload_sweep(const PointCloud& sweep) = 0;
  // A new cloud, in the same point order, with each point of a cloud with times (a sweep, or a downsampled
  // sweep) moved by deskew_point and its covariance, when estimated, by deskew_covariance; it keeps the times.
  // An empty table, or a cloud without times, moves nothing.
  virtual std::unique_ptr<BackendCloud> deskew(const BackendCloud& cloud, const DeskewTable& table) = 0;
  // Positions, covariances when estimated, and point times when the cloud has them.
  virtual PointCloud download(const BackendCloud& cloud) = 0;

  // Range filter, then one centroid per occupied voxel, ordered by voxel key (core/math/voxel_key.hpp); a
  // cloud with point times gives each centroid the mean time of its points, both summed in double in point order.
  virtual std::unique_ptr<BackendCloud> downsample(const BackendCloud& cloud, const DownsampleParams& params) = 0;
  // Exact k nearest neighbours (the point itself included, ties broken by index), then the covariance.
  virtual void estimate_covariances(BackendCloud& cloud, const CovarianceParams& params) = 0;
  virtual std::unique_ptr<BackendTarget> build_target(const std::vector<TargetPart>& parts,
                                                      const TargetParams& params) = 0;
  // H, b and the error of all correspondences of `source` moved by T_target_source.
  virtual LinearSystem6 linearize(const BackendTarget& target, const BackendCloud& source,
                                  const Rigidf& T_target_source, const CorrespondenceParams& params) = 0;

  // How many host threads core's own host-side work may use for this backend (core/parallel/host_tasks.hpp):
  // the feature front ends and the k-d trees they search.
  virtual int host_threads() const { return 1; }

  // Feature-wise methods, on the host threads for every backend: the searches walk core's k-d trees and
  // feature maps, which live on the host. factors[m][i] = matchers[m]->match(i, pose) for every feature of
  // every matcher (the edges' and the planes' in one parallel region).
  void match_features(const std::vector<const FeatureMatcher*>& matchers, const SweepPose& pose,
                      std::vector<std::vector<FeatureFactor>>& factors);
  // H, b and the error of all the factors at `pose` (core/math/feature_factor.hpp), each list summed on its
  // own and the lists' sums added in order.
  LinearSystem6 linearize_features(const std::vector<std::vector<FeatureFactor>>& factors, const SweepPose& pose,
                                   const FeatureCost& cost);
};

}  // namespace canyon
