#include "cuda/cuda_backend.hpp"

#include <cuda_runtime.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/types/error.hpp"
#include "cuda/check.hpp"
#include "cuda/covariances.hpp"
#include "cuda/cuda_types.hpp"
#include "cuda/deskew.hpp"
#include "cuda/device_probe.hpp"
#include "cuda/downsample.hpp"
#include "cuda/grid_search.hpp"
#include "cuda/knn.hpp"
#include "cuda/linearize.hpp"
#include "cuda/merge_parts.hpp"
#include "cuda/transfer.hpp"

namespace canyon::cuda {
namespace {

const CudaCloud& as_cuda(const BackendCloud& c, const DeviceContext* ctx) {
  const auto* p = dynamic_cast<const CudaCloud*>(&c);
  if (!p || p->ctx.get() != ctx) throw BackendError("cuda backend: the cloud was made by another backend");
  return *p;
}

CudaCloud& as_cuda(BackendCloud& c, const DeviceContext* ctx) {
  auto* p = dynamic_cast<CudaCloud*>(&c);
  if (!p || p->ctx.get() != ctx) throw BackendError("cuda backend: the cloud was made by another backend");
  return *p;
}

// The CPU backend's rules for k, so both backends accept and refuse the same inputs; plus the GPU's cap.
void check_neighbor_count(int k, std::size_t points) {
  if (k < 3) throw InputError("covariance estimation needs k >= 3 neighbours, got " + std::to_string(k));
  if (points < std::size_t(k)) {
    throw InputError("covariance estimation needs at least k = " + std::to_string(k) + " points, the cloud has " +
                     std::to_string(points));
  }
  if (k > kMaxNeighbors) {
    throw InputError("the cuda backend's neighbour search takes k <= " + std::to_string(kMaxNeighbors) + ", got " +
                     std::to_string(k));
  }
}

// The cloud's neighbour grid: covariances and a k-d tree target of the cloud share it.
const std::shared_ptr<const NeighborGrid>& cloud_grid(const std::shared_ptr<DeviceContext>& ctx,
                                                      const CudaCloud& cloud) {
  if (!cloud.grid) {
    cloud.grid = std::make_shared<const NeighborGrid>(build_neighbor_grid(
        ctx, cloud.data->points.data(), cloud.data->count, neighbor_cell_for_leaf(cloud.leaf), cloud.radius));
  }
  return cloud.grid;
}

DeviceBuffer<uint32_t> cloud_knn(const std::shared_ptr<DeviceContext>& ctx, const CudaCloud& cloud, int k) {
  check_neighbor_count(k, cloud.size());
  return knn_indices(ctx, *cloud_grid(ctx, cloud), cloud.data->points.data(), cloud.size(), k);
}

// A bound on |T p| for every p with |p| <= radius: the largest row norm of R times the radius, plus |t|.
float moved_radius(const Rigidf& T, float radius) {
  double row = 0.0;
  for (int i = 0; i < 3; ++i) {
    row = std::max(row, std::sqrt(double(T.R.m[3 * i]) * T.R.m[3 * i] + double(T.R.m[3 * i + 1]) * T.R.m[3 * i + 1] +
                                  double(T.R.m[3 * i + 2]) * T.R.m[3 * i + 2]));
  }
  const double t = std::sqrt(double(T.t.x) * T.t.x + double(T.t.y) * T.t.y + double(T.t.z) * T.t.z);
  return float(row * radius + t);
}

bool is_identity(const Rigidf& T) {
  const float I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) {
    if (T.R.m[i] != I[i]) return false;
  }
  return T.t.x == 0 && T.t.y == 0 && T.t.z == 0;
}

void check_indexable(std::size_t n) {
  if (n > std::size_t(std::numeric_limits<int32_t>::max())) {
    throw InputError("cuda backend: a cloud of " + std::to_string(n) + " points is more than it indexes");
  }
}

template <typename T>
std::vector<T> to_host(DeviceContext& ctx, const T* device, std::size_t n) {
  std::vector<T> out(n);
  copy_to_host(ctx, out.data(), device, n * sizeof(T));
  return out;
}

}  // namespace

bool device_available(std::string* why_not) {
  int count = 0;
  const cudaError_t err = cudaGetDeviceCount(&count);
  if (err != cudaSuccess) {
    cudaGetLastError();
    if (why_not) *why_not = std::string("no usable CUDA device: ") + cudaGetErrorString(err);
    return false;
  }
  if (count == 0) {
    if (why_not) *why_not = "no CUDA device found";
    return false;
  }
  return device_runs_kernels(0, why_not);
}

std::unique_ptr<Backend> make_cuda_backend(int device, std::size_t memory_pool_limit_bytes) {
  return std::make_unique<CudaBackend>(device, memory_pool_limit_bytes);
}

std::size_t CudaVoxelMapTarget::size() const {
  if (!voxels_known_) {
    ctx->make_current();
    uint32_t n = 0;
    copy_to_host(*ctx, &n, map.voxel_count.data(), sizeof(n));
    voxels_ = n;
    voxels_known_ = true;
  }
  return voxels_;
}

CudaBackend::CudaBackend(int device, std::size_t memory_pool_limit_bytes) {
  int count = 0;
  const cudaError_t err = cudaGetDeviceCount(&count);
  if (err != cudaSuccess) {
    cudaGetLastError();
    throw BackendError(std::string("cuda backend: no usable CUDA device: ") + cudaGetErrorString(err));
  }
  if (device < 0 || device >= count) {
    throw BackendError("cuda backend: there is no GPU " + std::to_string(device) + " (" + std::to_string(count) +
                       " found)");
  }
  std::string why;
  if (!device_runs_kernels(device, &why)) throw BackendError("cuda backend: " + why);
  ctx_ = std::make_shared<DeviceContext>(device, memory_pool_limit_bytes);
}

CudaBackend::~CudaBackend() = default;

std::string CudaBackend::device_name() const { return ctx_->device_name(); }

std::unique_ptr<BackendCloud> CudaBackend::upload(const PointCloud& cloud) {
  ctx_->make_current();
  StageScope stage(*ctx_, "upload");
  const std::size_t n = cloud.size();
  check_indexable(n);
  if (cloud.has_covariances() && cloud.covariances.size() != n) {
    throw InputError("cuda backend: the cloud has " + std::to_string(cloud.covariances.size()) +
                     " covariances for " + std::to_string(n) + " points");
  }
  auto out = std::make_unique<CudaCloud>(ctx_);
  CloudData& d = *out->data;
  d.count = n;
  d.points = DeviceBuffer<Vec3f>(ctx_, n, "the uploaded points");
  copy_to_device(*ctx_, d.points.data(), cloud.points.data(), n * sizeof(Vec3f));
  if (cloud.has_covariances()) {
    d.covariances = DeviceBuffer<Sym3f>(ctx_, n, "the uploaded covariances");
    copy_to_device(*ctx_, d.covariances.data(), cloud.covariances.data(), n * sizeof(Sym3f));
    d.with_covariances = true;
  }
  return out;
}

std::unique_ptr<BackendCloud> CudaBackend::upload_sweep(const PointCloud& sweep) {
  ctx_->make_current();
  StageScope stage(*ctx_, "upload");
  const std::size_t n = sweep.size();
  check_indexable(n);
  if (sweep.has_time() && sweep.time.size() != n) {
    throw InputError("cuda backend: the sweep has " + std::to_string(sweep.time.size()) + " point times for " +
                     std::to_string(n) + " points");
  }
  auto out = std::make_unique<CudaCloud>(ctx_);
  CloudData& d = *out->data;
  d.count = n;
  d.points = DeviceBuffer<Vec3f>(ctx_, n, "the uploaded points");
  if (!sweep.has_time()) {
    copy_to_device(*ctx_, d.points.data(), sweep.points.data(), n * sizeof(Vec3f));
    return out;
  }
  d.times = DeviceBuffer<float>(ctx_, n, "the uploaded point times");
  copy_to_device(*ctx_, {{d.points.data(), sweep.points.data(), n * sizeof(Vec3f)},
                         {d.times.data(), sweep.time.data(), n * sizeof(float)}});
  return out;
}

std::unique_ptr<BackendCloud> CudaBackend::deskew(const BackendCloud& c, const DeskewTable& table) {
  ctx_->make_current();
  StageScope stage(*ctx_, "deskew");
  const CudaCloud& cloud = as_cuda(c, ctx_.get());
  const CloudData& in = *cloud.data;
  const std::size_t n = in.count;
  const bool moves = !table.poses.empty() && in.times.size() >= n;
  if (moves && table.poses.size() != std::size_t(kDeskewSteps + 1)) {
    throw BackendError("cuda backend: a deskew table of " + std::to_string(table.poses.size()) + " poses");
  }
  auto out = std::make_unique<CudaCloud>(ctx_);
  out->leaf = cloud.leaf;
  out->radius = cloud.radius;
  if (moves) {
    for (const Rigidf& T : table.poses) out->radius = std::max(out->radius, moved_radius(T, cloud.radius));
  }
  CloudData& d = *out->data;
  d.count = n;
  d.points = DeviceBuffer<Vec3f>(ctx_, n, "the deskewed points");
  if (in.with_covariances) {
    d.covariances = DeviceBuffer<Sym3f>(ctx_, n, "the deskewed covariances");
    d.with_covariances = true;
  }
  const cudaStream_t stream = ctx_->stream();
  auto copy = [&](void* dst, const void* src, std::size_t bytes) {
    if (bytes > 0) CANYON_CUDA_CHECK(cudaMemcpyAsync(dst, src, bytes, cudaMemcpyDeviceToDevice, stream));
  };
  if (in.times.size() >= n && n > 0) {
    d.times = DeviceBuffer<float>(ctx_, n, "the deskewed point times");
    copy(d.times.data(), in.times.data(), n * sizeof(float));
  }
  if (!moves) {
    copy(d.points.data(), in.points.data(), n * sizeof(Vec3f));
    if (in.with_covariances) copy(d.covariances.data(), in.covariances.data(), n * sizeof(Sym3f));
    return out;
  }
  deskew_points(ctx_, in.points.data(), in.with_covariances ? in.covariances.data() : nullptr, in.times.data(), n,
                table.poses.data(), table.window, d.points.data(), in.with_covariances ? d.covariances.data() : nullptr);
  return out;
}

PointCloud CudaBackend::download(const BackendCloud& c) {
  ctx_->make_current();
  StageScope stage(*ctx_, "download");
  const CloudData& d = *as_cuda(c, ctx_.get()).data;
  PointCloud out;
  out.points = to_host(*ctx_, d.points.data(), d.count);
  if (d.with_covariances) out.covariances = to_host(*ctx_, d.covariances.data(), d.count);
  if (d.times.size() >= d.count && d.count > 0) out.time = to_host(*ctx_, d.times.data(), d.count);
  return out;
}

std::unique_ptr<BackendCloud> CudaBackend::downsample(const BackendCloud& c, const DownsampleParams& params) {
  ctx_->make_current();
  StageScope stage(*ctx_, "downsample");
  const CudaCloud& cloud = as_cuda(c, ctx_.get());
  const float* times = cloud.data->times.size() >= cloud.size() ? cloud.data->times.data() : nullptr;
  DownsampledPoints d = cuda::downsample(ctx_, cloud.data->points.data(), times, cloud.size(), params);
  auto out = std::make_unique<CudaCloud>(ctx_);
  out->data->points = std::move(d.points);
  out->data->times = std::move(d.times);
  out->data->count = d.count;
  out->leaf = params.leaf > 0.0f ? params.leaf : 0.0f;
  out->radius = std::min(cloud.radius, params.max_range);
  return out;
}

void CudaBackend::estimate_covariances(BackendCloud& c, const CovarianceParams& params) {
  ctx_->make_current();
  StageScope stage(*ctx_, "covariances");
  CudaCloud& cloud = as_cuda(c, ctx_.get());
  const DeviceBuffer<uint32_t> neighbors = cloud_knn(ctx_, cloud, params.k);
  DeviceBuffer<Sym3f> covariances(ctx_, cloud.size(), "the covariances");
  covariances_from_knn(ctx_, cloud.data->points.data(), cloud.size(), params.k, neighbors.data(),
                       params.regularization, covariances.data());
  cloud.data->covariances = std::move(covariances);
  cloud.data->with_covariances = true;
}

std::unique_ptr<BackendTarget> CudaBackend::build_target(const std::vector<TargetPart>& parts,
                                                         const TargetParams& params) {
  ctx_->make_current();
  StageScope stage(*ctx_, "build_target");
  bool covariances = true;
  float leaf = parts.empty() ? 0.0f : std::numeric_limits<float>::infinity();
  float radius = 0.0f;
  std::vector<DevicePart> device_parts;
  for (const auto& part : parts) {
    const CudaCloud& cloud = as_cuda(*part.cloud, ctx_.get());
    covariances = covariances && cloud.has_covariances();
    leaf = cloud.leaf > 0.0f ? std::min(leaf, cloud.leaf) : 0.0f;
    radius = std::max(radius, moved_radius(part.T_target_part, cloud.radius));
    const CloudData& d = *cloud.data;
    device_parts.push_back({d.points.data(), d.covariances.data(), d.count, part.T_target_part});
  }
  if (params.kind == TargetKind::kVoxelMap) {
    if (!covariances) throw BackendError("cuda backend: a voxel map needs clouds with covariances");
    const MergedCloud merged = merge_parts(ctx_, device_parts, true);
    auto out = std::make_unique<CudaVoxelMapTarget>(ctx_);
    out->map = build_voxel_map(ctx_, merged.points.data(), merged.covariances.data(), merged.size, radius,
                               params.voxel_resolution);
    return out;
  }
  if (params.kind == TargetKind::kNdtVoxelMap) {
    const MergedCloud merged = merge_parts(ctx_, device_parts, false);
    auto out = std::make_unique<CudaVoxelMapTarget>(ctx_);
    out->map = build_voxel_map(ctx_, merged.points.data(), nullptr, merged.size, radius, params.voxel_resolution,
                               params.ndt);
    out->ndt = true;
    return out;
  }
  // One cloud taken as it is (scan-to-scan odometry): share its points and its neighbour grid.
  if (parts.size() == 1 && is_identity(parts[0].T_target_part)) {
    const CudaCloud& cloud = as_cuda(*parts[0].cloud, ctx_.get());
    return std::make_unique<CudaKdTreeTarget>(ctx_, cloud.data, cloud_grid(ctx_, cloud));
  }
  MergedCloud merged = merge_parts(ctx_, device_parts, covariances);
  auto data = std::make_shared<CloudData>();
  data->points = std::move(merged.points);
  data->covariances = std::move(merged.covariances);
  data->count = merged.size;
  data->with_covariances = covariances;
  auto grid = std::make_shared<const NeighborGrid>(
      build_neighbor_grid(ctx_, data->points.data(), data->count, neighbor_cell_for_leaf(leaf), radius));
  return std::make_unique<CudaKdTreeTarget>(ctx_, std::move(data), std::move(grid));
}

// The one place this backend maps (factor, target) to its kernel.
LinearSystem6 CudaBackend::linearize(const BackendTarget& target, const BackendCloud& source,
                                     const Rigidf& T_target_source, const CorrespondenceParams& params) {
  ctx_->make_current();
  StageScope stage(*ctx_, "linearize");
  const CloudData& src = *as_cuda(source, ctx_.get()).data;
  const bool gicp = params.factor == FactorKind::kGicp;
  if (gicp && !src.with_covariances) throw BackendError("cuda backend: G-ICP and VGICP need source covariances");
  const SourceView view{src.points.data(), gicp ? src.covariances.data() : nullptr, src.count};
  const auto* kd = dynamic_cast<const CudaKdTreeTarget*>(&target);
  if (kd && kd->ctx == ctx_ && (gicp || params.factor == FactorKind::kPointToPoint)) {
    const CloudData& t = *kd->data;
    if (gicp && !t.with_covariances) throw BackendError("cuda backend: G-ICP needs target covariances");
    return linearize_nearest(ctx_, *kd->grid, t.points.data(), t.covariances.data(), view, T_target_source, params);
  }
  const auto* vm = dynamic_cast<const CudaVoxelMapTarget*>(&target);
  if (vm && vm->ctx == ctx_ && ((gicp && !vm->ndt) || (params.factor == FactorKind::kNdt && vm->ndt))) {
    if (gicp && params.neighbor_voxels != 1 && params.neighbor_voxels != 7 && params.neighbor_voxels != 27) {
      throw InputError("neighbour voxels must be 1, 7 or 27, got " + std::to_string(params.neighbor_voxels));
    }
    return linearize_voxels(ctx_, vm->map, view, T_target_source, params);
  }
  throw BackendError("cuda backend: no kernel pairs this factor with this target (or the target is another backend's)");
}

std::vector<uint32_t> CudaBackend::knn(const BackendCloud& c, int k) {
  ctx_->make_current();
  const CudaCloud& cloud = as_cuda(c, ctx_.get());
  const DeviceBuffer<uint32_t> neighbors = cloud_knn(ctx_, cloud, k);
  return to_host(*ctx_, neighbors.data(), neighbors.size());
}

VoxelMapContents CudaBackend::download_voxel_map(const BackendTarget& target) {
  ctx_->make_current();
  const auto* vm = dynamic_cast<const CudaVoxelMapTarget*>(&target);
  if (!vm || vm->ctx != ctx_) throw BackendError("cuda backend: the target is not a voxel map of this backend");
  const std::size_t n = vm->size();
  VoxelMapContents out;
  out.resolution = vm->map.resolution;
  out.keys = to_host(*ctx_, vm->map.keys.data(), n);
  out.means = to_host(*ctx_, vm->map.means.data(), n);
  out.covariances = to_host(*ctx_, vm->map.covariances.data(), n);
  out.counts = to_host(*ctx_, vm->map.counts.data(), n);
  return out;
}

void CudaBackend::set_stage_timing(bool on) { ctx_->set_stage_timing(on); }

std::vector<StageTime> CudaBackend::take_stage_times() {
  ctx_->make_current();
  return ctx_->take_stage_times();
}

std::size_t CudaBackend::device_bytes_in_use() const { return ctx_->bytes_in_use(); }

}  // namespace canyon::cuda
