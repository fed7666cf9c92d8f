#pragma once
// The options every subcommand that registers scans shares: method, backend, threads and the main
// parameters, applied over the defaults and an optional --config file.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "tools/backends/backend_factory.hpp"
#include "core/odometry/params.hpp"

namespace canyon::cli {

struct PipelineOptions {
  std::optional<std::string> method, ndt_search, robust_kernel;
  std::string backend = "auto";
  int threads = 0;
  int device = 0;  // the GPU, for the CUDA backend
  std::string config;
  std::optional<float> leaf, voxel_resolution, max_correspondence, min_range, max_range, kernel_scale;
  std::optional<int> neighbor_voxels, k, max_iterations;
  bool deskew = false;
  bool scan_to_model = false;
};

void add_pipeline_options(CLI::App& app, PipelineOptions& options);
// For counts (--threads, --max-frames): a whole number, 0 or more.
const CLI::Validator& count_validator();
// --threads: a count (0: OpenMP's default), capped at 4x the hardware threads with a notice on stderr.
CLI::Option* add_threads_option(CLI::App& app, int& threads, const std::string& help);
// --device: a GPU index for the CUDA backend.
CLI::Option* add_device_option(CLI::App& app, int& device);
// Throws InputError when --device names a GPU and the backend is the CPU.
void check_device(BackendKind kind, int device);
// Defaults, then --config, then the flags given.
OdometryParams resolve_params(const PipelineOptions& options);
std::unique_ptr<Backend> make_backend(const PipelineOptions& options);

}  // namespace canyon::cli
