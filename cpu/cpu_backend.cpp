#include "cpu/cpu_backend.hpp"

#include <omp.h>

#include "core/types/error.hpp"
#include "cpu/covariances.hpp"
#include "cpu/cpu_types.hpp"
#include "cpu/downsample.hpp"
#include "cpu/linearize.hpp"

namespace canyon::cpu {
namespace {

const CpuCloud& as_cpu(const BackendCloud& c) {
  const auto* p = dynamic_cast<const CpuCloud*>(&c);
  if (!p) throw BackendError("cpu backend: the cloud was made by another backend");
  return *p;
}

// The parts moved into the target frame, covariances rotated with them. Each point has its own slot, so the
// result is the same for any thread count.
PointCloud merge_parts(const std::vector<TargetPart>& parts, bool with_covariances, int threads) {
  PointCloud merged;
  std::size_t total = 0;
  for (const auto& part : parts) total += part.cloud->size();
  merged.points.resize(total);
  if (with_covariances) merged.covariances.resize(total);
  std::size_t offset = 0;
  for (const auto& part : parts) {
    const PointCloud& c = *as_cpu(*part.cloud).cloud;
    const Rigidf T = part.T_target_part;
    Vec3f* points = merged.points.data() + offset;
    Sym3f* covariances = with_covariances ? merged.covariances.data() + offset : nullptr;
    const std::ptrdiff_t n = std::ptrdiff_t(c.size());
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      points[i] = apply(T, c.points[i]);
      if (covariances) covariances[i] = rotate(T.R, c.covariances[i]);
    }
    offset += c.size();
  }
  return merged;
}

// The parts as a voxel map reads them, in place.
std::vector<PlacedCloud> placed(const std::vector<TargetPart>& parts) {
  std::vector<PlacedCloud> out;
  for (const auto& part : parts) out.push_back({as_cpu(*part.cloud).cloud.get(), part.T_target_part});
  return out;
}

bool is_identity(const Rigidf& T) {
  const float I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) {
    if (T.R.m[i] != I[i]) return false;
  }
  return T.t.x == 0 && T.t.y == 0 && T.t.z == 0;
}

}  // namespace

CpuBackend::CpuBackend(int threads) : threads_(threads > 0 ? threads : omp_get_max_threads()) {}

std::unique_ptr<BackendCloud> CpuBackend::upload(const PointCloud& cloud) {
  PointCloud c;
  c.points = cloud.points;
  c.covariances = cloud.covariances;
  return std::make_unique<CpuCloud>(std::move(c));
}

std::unique_ptr<BackendCloud> CpuBackend::upload_sweep(const PointCloud& sweep) {
  PointCloud c;
  c.points = sweep.points;
  c.time = sweep.time;
  return std::make_unique<CpuCloud>(std::move(c));
}

std::unique_ptr<BackendCloud> CpuBackend::deskew(const BackendCloud& sweep, const DeskewTable& table) {
  const PointCloud& in = *as_cpu(sweep).cloud;
  PointCloud out;
  out.time = in.time;
  if (table.poses.empty() || !in.has_time()) {
    out.points = in.points;
    out.covariances = in.covariances;
    return std::make_unique<CpuCloud>(std::move(out));
  }
  if (table.poses.size() != std::size_t(kDeskewSteps + 1)) {
    throw BackendError("cpu backend: a deskew table of " + std::to_string(table.poses.size()) + " poses");
  }
  const Rigidf* poses = table.poses.data();
  const bool covariances = in.has_covariances();
  out.points.resize(in.size());
  if (covariances) out.covariances.resize(in.size());
  const std::ptrdiff_t n = std::ptrdiff_t(in.size());
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    out.points[i] = deskew_point(poses, table.window, in.time[i], in.points[i]);
    if (covariances) out.covariances[i] = deskew_covariance(poses, table.window, in.time[i], in.covariances[i]);
  }
  return std::make_unique<CpuCloud>(std::move(out));
}

PointCloud CpuBackend::download(const BackendCloud& cloud) { return *as_cpu(cloud).cloud; }

std::unique_ptr<BackendCloud> CpuBackend::downsample(const BackendCloud& cloud, const DownsampleParams& params) {
  return std::make_unique<CpuCloud>(cpu::downsample(*as_cpu(cloud).cloud, params, threads_));
}

void CpuBackend::estimate_covariances(BackendCloud& cloud, const CovarianceParams& params) {
  auto* c = dynamic_cast<CpuCloud*>(&cloud);
  if (!c) throw BackendError("cpu backend: the cloud was made by another backend");
  if (!c->tree) c->tree = std::make_shared<const KdTree>(c->cloud->points, threads_);
  cpu::estimate_covariances(*c->cloud, *c->tree, params, threads_);
}

std::unique_ptr<BackendTarget> CpuBackend::build_target(const std::vector<TargetPart>& parts,
                                                        const TargetParams& params) {
  bool covariances = true;
  for (const auto& part : parts) covariances = covariances && part.cloud->has_covariances();
  if (params.kind == TargetKind::kVoxelMap) {
    if (!covariances) throw BackendError("cpu backend: a voxel map needs clouds with covariances");
    return std::make_unique<CpuVoxelMapTarget>(build_voxel_map(placed(parts), params.voxel_resolution, threads_),
                                               false);
  }
  if (params.kind == TargetKind::kNdtVoxelMap) {
    return std::make_unique<CpuVoxelMapTarget>(
        build_ndt_voxel_map(placed(parts), params.voxel_resolution, params.ndt, threads_), true);
  }
  // One cloud taken as it is (scan-to-scan odometry): share its points and the k-d tree of its covariances.
  if (parts.size() == 1 && is_identity(parts[0].T_target_part)) {
    const CpuCloud& c = as_cpu(*parts[0].cloud);
    auto tree = c.tree ? c.tree : std::make_shared<const KdTree>(c.cloud->points, threads_);
    return std::make_unique<CpuKdTreeTarget>(c.cloud, std::move(tree));
  }
  auto merged = std::make_shared<const PointCloud>(merge_parts(parts, covariances, threads_));
  auto tree = std::make_shared<const KdTree>(merged->points, threads_);
  return std::make_unique<CpuKdTreeTarget>(std::move(merged), std::move(tree));
}

LinearSystem6 CpuBackend::linearize(const BackendTarget& target, const BackendCloud& source,
                                    const Rigidf& T_target_source, const CorrespondenceParams& params) {
  return cpu::linearize(target, *as_cpu(source).cloud, T_target_source, params, threads_);
}

}  // namespace canyon::cpu
