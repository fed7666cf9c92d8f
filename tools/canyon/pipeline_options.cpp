#include "tools/canyon/pipeline_options.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "core/registration/methods.hpp"
#include "core/types/error.hpp"

namespace canyon::cli {
namespace {

// More OpenMP threads than a few per hardware thread only add switching and a stack each (10000 of them
// reserve gigabytes); 4x still lets one oversubscribe on purpose, and the results are the same for any count.
int max_threads() { return 4 * int(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace

const CLI::Validator& count_validator() {
  static const CLI::Validator count(
      [](std::string& value) {
        long long n = 0;
        if (CLI::detail::lexical_cast(value, n) && n >= 0) return std::string();
        return "must be a whole number, 0 or more, not " + value;
      },
      "COUNT");
  return count;
}

CLI::Option* add_threads_option(CLI::App& app, int& threads, const std::string& help) {
  return app.add_option("--threads", threads, help)->check(count_validator())->transform([](std::string value) {
    int n = 0;
    if (!CLI::detail::lexical_cast(value, n) || n <= max_threads()) return value;
    std::fprintf(stderr, "canyon: --threads %d capped at %d, 4x this machine's hardware threads\n", n, max_threads());
    return std::to_string(max_threads());
  });
}

CLI::Option* add_device_option(CLI::App& app, int& device) {
  return app.add_option("--device", device, "the GPU for the cuda backend, by index (default 0, the first)")
      ->check(count_validator());
}

void check_device(BackendKind kind, int device) {
  if (kind == BackendKind::kCpu && device != 0) {
    throw InputError("--device " + std::to_string(device) + " picks a GPU, but --backend cpu runs on the CPU");
  }
}

void add_pipeline_options(CLI::App& app, PipelineOptions& o) {
  app.add_option("--method", o.method, "registration method (default gicp): " + method_list() +
                                            "; `canyon methods` describes them");
  std::string backends;
  for (const auto& b : backend_names()) backends += (backends.empty() ? "" : ", ") + b.name;
  app.add_option("--backend", o.backend, backends)->capture_default_str();
  add_threads_option(app, o.threads, "CPU threads (default: OMP_NUM_THREADS or all cores)");
  add_device_option(app, o.device);
  app.add_option("--config", o.config, "JSON parameter file (e.g. a previous summary.json)");
  app.add_option("--downsample", o.leaf, "voxel-grid leaf in metres (default 0.25; 0 keeps every point)");
  app.add_option("--voxel-resolution", o.voxel_resolution, "VGICP and NDT voxel size in metres (default 1.0)");
  app.add_option("--ndt-search", o.ndt_search, "NDT neighbour voxels: kdtree, direct26, direct7, direct1 (default: "
                                               "the method's own, ndt kdtree, ndt-omp direct7)");
  app.add_option("--neighbor-voxels", o.neighbor_voxels, "VGICP neighbour voxels: 1, 7 or 27 (default 1)");
  app.add_option("--max-correspondence", o.max_correspondence, "G-ICP/ICP max correspondence distance, m (default 1)");
  app.add_option("--robust-kernel", o.robust_kernel,
                 "point-wise methods: none, huber or geman-mcclure on each residual (default none; README: Moving "
                 "objects)");
  app.add_option("--kernel-scale", o.kernel_scale,
                 "the robust kernel's scale: Mahalanobis for gicp/vgicp, metres for icp (default 1)");
  app.add_option("-k,--neighbors", o.k, "neighbours per covariance (default 10)");
  app.add_option("--min-range", o.min_range, "drop points closer than this, m (default 0.5)");
  app.add_option("--max-range", o.max_range, "drop points beyond this, m (default 120)");
  app.add_option("--max-iterations", o.max_iterations, "registration iteration cap (default 20; NDT 35)");
  app.add_flag("--deskew", o.deskew, "undistort each scan from its per-point times (constant velocity)");
  app.add_flag("--scan-to-model", o.scan_to_model, "register to a local map of keyframes, not the last scan");
}

OdometryParams resolve_params(const PipelineOptions& o) {
  // The method's own defaults first: the one named by --method, else by the config file, else gicp's.
  OdometryParams p;
  if (!o.config.empty()) update_from_file(p, o.config);
  p = defaults_for(o.method ? *o.method : p.method);
  if (!o.config.empty()) update_from_file(p, o.config);
  if (o.method) p.method = *o.method;
  if (o.leaf) p.downsample.leaf = *o.leaf;
  if (o.voxel_resolution) p.voxel_resolution = *o.voxel_resolution;
  if (o.neighbor_voxels) p.neighbor_voxels = *o.neighbor_voxels;
  if (o.max_correspondence) p.max_correspondence_distance = *o.max_correspondence;
  if (o.k) p.covariance.k = *o.k;
  if (o.robust_kernel) p.robust_kernel.type = parse_robust_kernel(*o.robust_kernel);
  if (o.kernel_scale) p.robust_kernel.scale = *o.kernel_scale;
  if (o.min_range) p.downsample.min_range = *o.min_range;
  if (o.max_range) p.downsample.max_range = *o.max_range;
  if (o.max_iterations) {
    p.solver.max_iterations = *o.max_iterations;
    p.ndt.solver.max_iterations = *o.max_iterations;
  }
  if (o.ndt_search) p.ndt.search = *o.ndt_search;
  if (o.deskew) p.deskew = true;
  if (o.scan_to_model) p.scan_to_model = true;
  validate(p);
  return p;
}

std::unique_ptr<Backend> make_backend(const PipelineOptions& o) {
  BackendKind kind = parse_backend_kind(o.backend);
  check_device(kind, o.device);
  // auto means the fastest backend that runs the method: a method the CUDA backend lacks takes the CPU.
  const std::string method = resolve_params(o).method;
  if (kind == BackendKind::kAuto && !runs_on(find_method(method), "cuda")) kind = BackendKind::kCpu;
  return canyon::make_backend(kind, o.threads, o.device);
}

}  // namespace canyon::cli
