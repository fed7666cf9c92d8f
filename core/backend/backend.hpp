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
#include "core/math/linear_system.hpp"
#include "core/math/rigid.hpp"
#include "core/math/robust_kernel.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon {

// A cloud resident in a backend: positions, and covariances once estimated.
class BackendCloud {
 public:
  virtual ~BackendCloud() = default;
  virtual std::size_t size() const = 0;
  virtual bool has_covariances() const = 0;
};

// A registration target built from one or more clouds: a k-d tree (G-ICP, ICP) or a Gaussian voxel map (VGICP).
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

struct CovarianceParams {
  int k = 10;
  CovarianceRegularization regularization = CovarianceRegularization::kPlane;
};

enum class TargetKind { kKdTree, kVoxelMap };

struct TargetParams {
  TargetKind kind = TargetKind::kKdTree;
  float voxel_resolution = 1.0f;  // kVoxelMap only
};

enum class FactorKind { kGicp, kPointToPoint };

struct CorrespondenceParams {
  FactorKind factor = FactorKind::kGicp;
  float max_distance = 1.0f;  // k-d tree targets: nearest neighbours further than this are ignored
  int neighbor_voxels = 1;    // voxel-map targets: 1, 7 or 27 voxels around each transformed point
  RobustKernel kernel{0.0f};
};

// One part of a target: a cloud and the transform that takes it into the target's frame.
struct TargetPart {
  const BackendCloud* cloud;
  Rigidf T_target_part;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;

  virtual std::unique_ptr<BackendCloud> upload(const PointCloud& cloud) = 0;
  // Positions and, when estimated, covariances.
  virtual PointCloud download(const BackendCloud& cloud) = 0;

  // Range filter, then one centroid per occupied voxel, ordered by voxel key (core/math/voxel_key.hpp).
  virtual std::unique_ptr<BackendCloud> downsample(const BackendCloud& cloud, const DownsampleParams& params) = 0;
  // Exact k nearest neighbours (the point itself included, ties broken by index), then the covariance.
  virtual void estimate_covariances(BackendCloud& cloud, const CovarianceParams& params) = 0;
  virtual std::unique_ptr<BackendTarget> build_target(const std::vector<TargetPart>& parts,
                                                      const TargetParams& params) = 0;
  // H, b and the error of all correspondences of `source` moved by T_target_source.
  virtual LinearSystem6 linearize(const BackendTarget& target, const BackendCloud& source,
                                  const Rigidf& T_target_source, const CorrespondenceParams& params) = 0;
};

enum class BackendKind { kAuto, kCpu, kCuda };

BackendKind parse_backend_kind(const std::string& name);
// kAuto picks the GPU when one is present and the CPU otherwise (with a notice on stderr).
// kCuda without a usable GPU throws BackendError. `threads` <= 0 keeps OpenMP's default.
std::unique_ptr<Backend> make_backend(BackendKind kind, int threads = 0);
bool cuda_backend_available(std::string* why_not = nullptr);

}  // namespace canyon
