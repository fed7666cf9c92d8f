#pragma once
// Every parameter of the odometry pipeline, with named defaults. The defaults follow small_gicp's
// benchmark settings (leaf 0.25 m, k = 10, max correspondence 1 m, VGICP voxel 1 m).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/registration/solver.hpp"

namespace canyon {

struct KeyframeParams {
  double translation = 1.0;   // m: a new keyframe once the sensor moved this far from the last one...
  double rotation_deg = 10.0;  // ...or turned this much
  int window = 20;            // keyframes kept in the local map
};

// Thresholds of the per-frame verdict (core/odometry/frame_health.hpp), measured on canyon's simulator with
// gicp: frames within 0.2 m / 2 deg of the truth matched >= 77% of their points (5th percentile) on a 2 Hz
// handheld drive and >= 99% on the canyon preset, failed ones a median 42%; vgicp's right registrations on the
// handheld drive (one 1 m voxel per point) matched >= 59%, hence 0.5. H's translation eigenvalue ratio
// is 0.0034-0.0039 on every corridor frame and >= 0.108 on every canyon, open and viaduct frame.
// The share is also held against the median of the last 10 good frames': right registrations on the handheld
// drives matched >= 0.85 of it, a wrong one that matched 55% of a local map (its absolute test passed) 0.57.
struct HealthParams {
  double min_inlier_ratio = 0.5;
  double min_relative_inlier_ratio = 0.8;
  double min_translation_conditioning = 0.02;
};

// Re-registration of a point-wise frame that failed its health check (core/odometry/recovery.hpp). Each
// hypothesis is aligned on Gaussian voxel maps of 2 * coarse_leaf, then coarse_leaf, before the method runs
// from it. On canyon's 2 Hz handheld drives (20-50 deg between frames, 1.5-5 m of travel) zero motion, the
// prediction and the predicted travel (its world direction kept) at 0, +-30 and +-60 deg of yaw lost 2-17 of
// 354 frames where the prediction alone lost 262-271; +-30 alone lost 5-19, missing turns of 50 deg. Rolled and
// pitched by +-15 deg as well, vgicp scan-to-model with Huber 0.3 lost 3 where it lost 5 (a turn mostly in roll
// and pitch, canyon seed 1 frame 51, came back). The coarse alignment does not close 15 deg of yaw: a yaw
// every 15 deg (+-15 and +-45 added) brought back canyon seed 1 frame 58, 16 deg from 0 and 14 from -30
// (Geman-McClure 1, scan-to-scan: 4 -> 2 failed frames for gicp and vgicp; benchmarks/RESULTS.md).
struct RecoveryParams {
  bool enabled = true;
  float coarse_leaf = 2.0f;                                       // m
  std::vector<double> yaw_offsets_deg{-60.0, -45.0, -30.0, -15.0, 15.0, 30.0, 45.0, 60.0};  // about z, beside 0
  std::vector<double> tilt_offsets_deg{-15.0, 15.0};  // roll (about x) and pitch (about y), at yaw 0
  int coarse_iterations = 30;
};

// NDT and NDT-OMP (core/registration/ndt_solver.hpp); the voxel size is voxel_resolution (PCL's and
// ndt_omp's default 1.0 m; the paper's outdoor runs used 3.0 m).
struct NdtParams {
  std::string search = "default";  // the method's own (ndt: kdtree, ndt-omp: direct7), or one of them by name
  NdtSolverParams solver;
  NdtVoxelParams voxels;
};

// The feature-wise methods (loam, aloam, floam): each runs its original's HDL-32E defaults
// (core/odometry/feature_variant.cpp); these keys choose among the documented departures.
struct LoamParams {
  bool fixed = false;              // correct the originals' quirks (the NOTEs of shared/docs/loam-family.md)
  std::string lidar = "hdl32e";    // the fan a ring formula assumes when a scan has no ring field
  int startup_frames = 0;          // scans ignored at the start (loam_velodyne's systemDelay is 20)
  // loam: move each point by the sweep's motion interpolated to its time. It assumes consecutive sweeps
  // (the motion between frames is the motion over a sweep); false treats every scan as rigid.
  bool deskew = true;
  float floam_map_resolution = 0.4f;  // F-LOAM's map_resolution: edge leaf, twice it the surface leaf
};

struct OdometryParams {
  std::string method = "gicp";
  DownsampleParams downsample{0.25f, 0.5f, 120.0f};
  CovarianceParams covariance{10, CovarianceRegularization::kPlane};
  float voxel_resolution = 1.0f;
  int neighbor_voxels = 1;
  float max_correspondence_distance = 1.0f;
  RobustKernel robust_kernel;  // none, as the originals run; see README "Moving objects"
  SolverParams solver;
  NdtParams ndt;
  bool deskew = false;         // undistort each scan from its per-point times, constant velocity
  bool scan_to_model = false;  // register to a local map of keyframes instead of the previous scan
  KeyframeParams keyframes;
  HealthParams health;
  RecoveryParams recovery;
  LoamParams loam;
};

// The parameters a run of `method` starts from: the defaults above with the method's own settings over them
// (Method::defaults: hybrid's scan-to-model, deskew and robust kernel). InputError for an unknown method.
OdometryParams defaults_for(const std::string& method);

nlohmann::json to_json(const OdometryParams& params);
// Keys present in `j` override `params`; an unknown key or a wrong type is an InputError naming `source`.
void update_from_json(OdometryParams& params, const nlohmann::json& j, const std::string& source);
// A JSON config file, as written by to_json (e.g. the "parameters" object of a summary.json).
void update_from_file(OdometryParams& params, const std::filesystem::path& path);
// Throws InputError when a value is out of range (negative leaf, k < 3, neighbour voxels not 1/7/27, ...).
void validate(const OdometryParams& params);

// "none", "huber", "geman-mcclure"; InputError listing them for another name.
RobustKernelType parse_robust_kernel(const std::string& name);
const char* robust_kernel_name(RobustKernelType type);
// "kdtree", "direct26", "direct7", "direct1"; InputError listing them for another name.
NdtSearch parse_ndt_search(const std::string& name);
const char* ndt_search_name(NdtSearch search);

}  // namespace canyon
