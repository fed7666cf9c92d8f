#include "core/odometry/params.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <type_traits>

#include "core/registration/methods.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

using nlohmann::json;

const char* regularization_name(CovarianceRegularization r) {
  switch (r) {
    case CovarianceRegularization::kPlane: return "plane";
    case CovarianceRegularization::kMinEigenvalue: return "min_eigenvalue";
    case CovarianceRegularization::kNone: return "none";
  }
  return "plane";
}

const std::pair<RobustKernelType, const char*> kKernels[] = {{RobustKernelType::kNone, "none"},
                                                            {RobustKernelType::kHuber, "huber"},
                                                            {RobustKernelType::kGemanMcClure, "geman-mcclure"}};

CovarianceRegularization parse_regularization(const std::string& s, const std::string& source) {
  if (s == "plane") return CovarianceRegularization::kPlane;
  if (s == "min_eigenvalue") return CovarianceRegularization::kMinEigenvalue;
  if (s == "none") return CovarianceRegularization::kNone;
  throw InputError(source + ": covariance.regularization must be plane, min_eigenvalue or none, got '" + s + "'");
}

// nlohmann turns a number into T with a plain cast, which cuts a fraction silently and is undefined behaviour
// for a number beyond T's range; an empty string when `v` fits T (or is no number: nlohmann's own type check
// then applies), else what T takes. The lists (of doubles) hold any JSON number.
template <typename T>
std::string misfit(const json& v) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    using Limits = std::numeric_limits<T>;
    const std::string range = "integers from " + std::to_string(Limits::min()) + " to " + std::to_string(Limits::max());
    if (v.is_number_unsigned()) return v.get<uint64_t>() <= uint64_t(Limits::max()) ? "" : range;
    if (v.is_number_integer()) {
      const int64_t x = v.get<int64_t>();
      return x >= int64_t(Limits::min()) && (x < 0 || uint64_t(x) <= uint64_t(Limits::max())) ? "" : range;
    }
    if (!v.is_number_float()) return "";
    // A whole number written as 20.0 is read as 20.
    const double x = v.get<double>();
    return std::trunc(x) == x && x >= double(Limits::min()) && x < double(Limits::max()) + 1.0 ? "" : range;
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number_float()) return "";
    const double x = v.get<double>();
    if (!std::isfinite(x) || std::abs(x) <= double(std::numeric_limits<T>::max())) return "";
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%g", double(std::numeric_limits<T>::max()));
    return std::string("numbers of magnitude up to ") + limit;
  } else {
    return "";
  }
}

// Reads j[key] into out when present, with a message naming the key on a type mismatch or a number out of range.
template <typename T>
void read(const json& j, const char* key, T& out, const std::string& source, const std::string& prefix) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (const std::string m = misfit<T>(v); !m.empty()) {
    throw InputError(source + ": '" + prefix + key + "' takes " + m + ", got " + v.dump());
  }
  try {
    out = v.get<T>();
  } catch (const json::exception&) {
    throw InputError(source + ": '" + prefix + key + "' has the wrong type (" + v.dump() + ")");
  }
}

void reject_unknown(const json& j, std::initializer_list<const char*> keys, const std::string& source,
                    const std::string& prefix) {
  if (!j.is_object()) throw InputError(source + ": '" + prefix + "' must be an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) throw InputError(source + ": unknown parameter '" + prefix + it.key() + "'");
  }
}

const std::pair<NdtSearch, const char*> kNdtSearches[] = {{NdtSearch::kKdTree, "kdtree"},
                                                           {NdtSearch::kDirect26, "direct26"},
                                                           {NdtSearch::kDirect7, "direct7"},
                                                           {NdtSearch::kDirect1, "direct1"}};

}  // namespace

RobustKernelType parse_robust_kernel(const std::string& name) {
  for (const auto& [type, n] : kKernels) {
    if (name == n) return type;
  }
  throw InputError("robust_kernel.type must be none, huber or geman-mcclure, got '" + name + "'");
}

const char* robust_kernel_name(RobustKernelType type) {
  for (const auto& [t, n] : kKernels) {
    if (t == type) return n;
  }
  return "none";
}

NdtSearch parse_ndt_search(const std::string& name) {
  std::string known;
  for (const auto& [mode, n] : kNdtSearches) {
    if (name == n) return mode;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError("unknown NDT search '" + name + "' (known: " + known + ", or default for the method's own)");
}

const char* ndt_search_name(NdtSearch search) {
  for (const auto& [mode, n] : kNdtSearches) {
    if (mode == search) return n;
  }
  return "direct7";
}

OdometryParams defaults_for(const std::string& method) {
  const Method& m = find_method(method);
  OdometryParams p;
  p.method = m.name;
  if (!m.defaults.empty()) update_from_json(p, json::parse(m.defaults), "the defaults of " + m.name);
  return p;
}

json to_json(const OdometryParams& p) {
  return {
      {"method", p.method},
      {"downsample", {{"leaf", p.downsample.leaf}, {"min_range", p.downsample.min_range},
                      {"max_range", p.downsample.max_range}}},
      {"covariance", {{"k", p.covariance.k}, {"regularization", regularization_name(p.covariance.regularization)}}},
      {"voxel_resolution", p.voxel_resolution},
      {"neighbor_voxels", p.neighbor_voxels},
      {"max_correspondence_distance", p.max_correspondence_distance},
      {"robust_kernel", {{"type", robust_kernel_name(p.robust_kernel.type)}, {"scale", p.robust_kernel.scale}}},
      {"solver", {{"max_iterations", p.solver.max_iterations}, {"levenberg_marquardt", p.solver.levenberg_marquardt},
                  {"initial_lambda", p.solver.initial_lambda}, {"max_inner_iterations", p.solver.max_inner_iterations},
                  {"rotation_epsilon", p.solver.rotation_epsilon},
                  {"translation_epsilon", p.solver.translation_epsilon},
                  {"degeneracy_ratio", p.solver.degeneracy_ratio}}},
      {"ndt", {{"search", p.ndt.search}, {"outlier_ratio", p.ndt.solver.outlier_ratio},
               {"step_size", p.ndt.solver.step_size}, {"transformation_epsilon", p.ndt.solver.transformation_epsilon},
               {"max_iterations", p.ndt.solver.max_iterations}, {"pcl_convergence", p.ndt.solver.pcl_convergence},
               {"min_points_per_voxel", p.ndt.voxels.min_points},
               {"eigenvalue_ratio", p.ndt.voxels.eigenvalue_ratio}}},
      {"deskew", p.deskew},
      {"scan_to_model", p.scan_to_model},
      {"keyframes", {{"translation", p.keyframes.translation}, {"rotation_deg", p.keyframes.rotation_deg},
                     {"window", p.keyframes.window}}},
      {"health", {{"min_inlier_ratio", p.health.min_inlier_ratio},
                  {"min_relative_inlier_ratio", p.health.min_relative_inlier_ratio},
                  {"min_translation_conditioning", p.health.min_translation_conditioning}}},
      {"recovery", {{"enabled", p.recovery.enabled}, {"coarse_leaf", p.recovery.coarse_leaf},
                    {"yaw_offsets_deg", p.recovery.yaw_offsets_deg},
                    {"tilt_offsets_deg", p.recovery.tilt_offsets_deg},
                    {"coarse_iterations", p.recovery.coarse_iterations}}},
      {"loam", {{"fixed", p.loam.fixed}, {"lidar", p.loam.lidar}, {"startup_frames", p.loam.startup_frames},
                {"deskew", p.loam.deskew},
                {"floam_map_resolution", p.loam.floam_map_resolution}}},
  };
}

void update_from_json(OdometryParams& p, const json& j, const std::string& source) {
  reject_unknown(j, {"method", "downsample", "covariance", "voxel_resolution", "neighbor_voxels",
                     "max_correspondence_distance", "robust_kernel", "solver", "ndt", "deskew", "scan_to_model",
                     "keyframes", "health", "recovery", "loam"},
                 source, "");
  read(j, "method", p.method, source, "");
  if (j.contains("downsample")) {
    const json& d = j["downsample"];
    reject_unknown(d, {"leaf", "min_range", "max_range"}, source, "downsample.");
    read(d, "leaf", p.downsample.leaf, source, "downsample.");
    read(d, "min_range", p.downsample.min_range, source, "downsample.");
    read(d, "max_range", p.downsample.max_range, source, "downsample.");
  }
  if (j.contains("covariance")) {
    const json& c = j["covariance"];
    reject_unknown(c, {"k", "regularization"}, source, "covariance.");
    read(c, "k", p.covariance.k, source, "covariance.");
    std::string reg = regularization_name(p.covariance.regularization);
    read(c, "regularization", reg, source, "covariance.");
    p.covariance.regularization = parse_regularization(reg, source);
  }
  read(j, "voxel_resolution", p.voxel_resolution, source, "");
  read(j, "neighbor_voxels", p.neighbor_voxels, source, "");
  read(j, "max_correspondence_distance", p.max_correspondence_distance, source, "");
  if (j.contains("robust_kernel")) {
    const json& r = j["robust_kernel"];
    reject_unknown(r, {"type", "scale"}, source, "robust_kernel.");
    std::string type = robust_kernel_name(p.robust_kernel.type);
    read(r, "type", type, source, "robust_kernel.");
    try {
      p.robust_kernel.type = parse_robust_kernel(type);
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
    read(r, "scale", p.robust_kernel.scale, source, "robust_kernel.");
  }
  if (j.contains("solver")) {
    const json& s = j["solver"];
    reject_unknown(s, {"max_iterations", "levenberg_marquardt", "initial_lambda", "max_inner_iterations",
                       "rotation_epsilon", "translation_epsilon", "degeneracy_ratio"},
                   source, "solver.");
    read(s, "max_iterations", p.solver.max_iterations, source, "solver.");
    read(s, "levenberg_marquardt", p.solver.levenberg_marquardt, source, "solver.");
    read(s, "initial_lambda", p.solver.initial_lambda, source, "solver.");
    read(s, "max_inner_iterations", p.solver.max_inner_iterations, source, "solver.");
    read(s, "rotation_epsilon", p.solver.rotation_epsilon, source, "solver.");
    read(s, "translation_epsilon", p.solver.translation_epsilon, source, "solver.");
    read(s, "degeneracy_ratio", p.solver.degeneracy_ratio, source, "solver.");
  }
  if (j.contains("ndt")) {
    const json& n = j["ndt"];
    reject_unknown(n, {"search", "outlier_ratio", "step_size", "transformation_epsilon", "max_iterations",
                       "pcl_convergence", "min_points_per_voxel", "eigenvalue_ratio"},
                   source, "ndt.");
    read(n, "search", p.ndt.search, source, "ndt.");
    read(n, "outlier_ratio", p.ndt.solver.outlier_ratio, source, "ndt.");
    read(n, "step_size", p.ndt.solver.step_size, source, "ndt.");
    read(n, "transformation_epsilon", p.ndt.solver.transformation_epsilon, source, "ndt.");
    read(n, "max_iterations", p.ndt.solver.max_iterations, source, "ndt.");
    read(n, "pcl_convergence", p.ndt.solver.pcl_convergence, source, "ndt.");
    read(n, "min_points_per_voxel", p.ndt.voxels.min_points, source, "ndt.");
    read(n, "eigenvalue_ratio", p.ndt.voxels.eigenvalue_ratio, source, "ndt.");
  }
  read(j, "deskew", p.deskew, source, "");
  read(j, "scan_to_model", p.scan_to_model, source, "");
  if (j.contains("keyframes")) {
    const json& k = j["keyframes"];
    reject_unknown(k, {"translation", "rotation_deg", "window"}, source, "keyframes.");
    read(k, "translation", p.keyframes.translation, source, "keyframes.");
    read(k, "rotation_deg", p.keyframes.rotation_deg, source, "keyframes.");
    read(k, "window", p.keyframes.window, source, "keyframes.");
  }
  if (j.contains("health")) {
    const json& h = j["health"];
    reject_unknown(h, {"min_inlier_ratio", "min_relative_inlier_ratio", "min_translation_conditioning"}, source,
                   "health.");
    read(h, "min_inlier_ratio", p.health.min_inlier_ratio, source, "health.");
    read(h, "min_relative_inlier_ratio", p.health.min_relative_inlier_ratio, source, "health.");
    read(h, "min_translation_conditioning", p.health.min_translation_conditioning, source, "health.");
  }
  if (j.contains("recovery")) {
    const json& r = j["recovery"];
    reject_unknown(r, {"enabled", "coarse_leaf", "yaw_offsets_deg", "tilt_offsets_deg", "coarse_iterations"}, source,
                   "recovery.");
    read(r, "enabled", p.recovery.enabled, source, "recovery.");
    read(r, "coarse_leaf", p.recovery.coarse_leaf, source, "recovery.");
    read(r, "yaw_offsets_deg", p.recovery.yaw_offsets_deg, source, "recovery.");
    read(r, "tilt_offsets_deg", p.recovery.tilt_offsets_deg, source, "recovery.");
    read(r, "coarse_iterations", p.recovery.coarse_iterations, source, "recovery.");
  }
  if (j.contains("loam")) {
    const json& l = j["loam"];
    reject_unknown(l, {"fixed", "lidar", "startup_frames", "deskew", "floam_map_resolution"}, source, "loam.");
    read(l, "deskew", p.loam.deskew, source, "loam.");
    read(l, "fixed", p.loam.fixed, source, "loam.");
    read(l, "lidar", p.loam.lidar, source, "loam.");
    read(l, "startup_frames", p.loam.startup_frames, source, "loam.");
    read(l, "floam_map_resolution", p.loam.floam_map_resolution, source, "loam.");
  }
}

void update_from_file(OdometryParams& params, const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("config " + path.string() + ": is a directory");
  std::ifstream in(path);
  if (!in) throw InputError("config " + path.string() + ": cannot open");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double (1e400)
    throw InputError("config " + path.string() + ": not valid JSON (" + e.what() + ")");
  } catch (const std::exception& e) {  // a read error
    throw InputError("config " + path.string() + ": cannot read (" + e.what() + ")");
  }
  if (j.contains("parameters") && j["parameters"].is_object()) j = j["parameters"];
  update_from_json(params, j, "config " + path.string());
}

void validate(const OdometryParams& p) {
  find_method(p.method);
  auto fail = [](const std::string& what) { throw InputError("invalid parameter: " + what); };
  if (!(p.downsample.leaf >= 0.0f)) fail("downsample.leaf must be >= 0");
  if (!(p.downsample.min_range >= 0.0f) || !(p.downsample.max_range > p.downsample.min_range))
    fail("downsample ranges need 0 <= min_range < max_range");
  if (p.covariance.k < 3 || p.covariance.k > 64) fail("covariance.k must be in 3..64");
  if (!(p.voxel_resolution > 0.0f)) fail("voxel_resolution must be > 0");
  if (p.neighbor_voxels != 1 && p.neighbor_voxels != 7 && p.neighbor_voxels != 27) fail("neighbor_voxels must be 1, 7 or 27");
  if (!(p.max_correspondence_distance > 0.0f)) fail("max_correspondence_distance must be > 0");
  if (!(p.robust_kernel.scale > 0.0f && std::isfinite(p.robust_kernel.scale)))
    fail("robust_kernel.scale must be a finite number > 0");
  if (p.solver.max_iterations < 1) fail("solver.max_iterations must be >= 1");
  if (!(p.solver.degeneracy_ratio >= 0.0 && p.solver.degeneracy_ratio < 1.0)) fail("solver.degeneracy_ratio must be in [0, 1)");
  if (p.keyframes.window < 1) fail("keyframes.window must be >= 1");
  if (!(p.health.min_inlier_ratio >= 0.0 && p.health.min_inlier_ratio <= 1.0))
    fail("health.min_inlier_ratio must be in [0, 1]");
  if (!(p.health.min_relative_inlier_ratio >= 0.0 && p.health.min_relative_inlier_ratio <= 1.0))
    fail("health.min_relative_inlier_ratio must be in [0, 1]");
  if (!(p.health.min_translation_conditioning >= 0.0 && p.health.min_translation_conditioning <= 1.0))
    fail("health.min_translation_conditioning must be in [0, 1]");
  if (!(p.recovery.coarse_leaf > 0.0f && p.recovery.coarse_leaf <= 100.0f))
    fail("recovery.coarse_leaf must be in (0, 100] m");
  for (double yaw : p.recovery.yaw_offsets_deg) {
    if (!(std::abs(yaw) <= 180.0)) fail("recovery.yaw_offsets_deg must lie in [-180, 180]");
  }
  for (double tilt : p.recovery.tilt_offsets_deg) {
    if (!(std::abs(tilt) <= 90.0)) fail("recovery.tilt_offsets_deg must lie in [-90, 90]");
  }
  if (p.recovery.coarse_iterations < 1) fail("recovery.coarse_iterations must be >= 1");
  if (p.ndt.search != "default") parse_ndt_search(p.ndt.search);
  if (p.loam.lidar != "hdl32e" && p.loam.lidar != "vlp16" && p.loam.lidar != "hdl64e")
    fail("loam.lidar must be hdl32e, vlp16 or hdl64e, got '" + p.loam.lidar + "'");
  if (p.loam.startup_frames < 0) fail("loam.startup_frames must be >= 0");
  if (!(p.loam.floam_map_resolution > 0.0f)) fail("loam.floam_map_resolution must be > 0");
  if (!(p.ndt.solver.outlier_ratio > 0.0 && p.ndt.solver.outlier_ratio < 1.0)) fail("ndt.outlier_ratio must be in (0, 1)");
  if (!(p.ndt.solver.step_size > 0.0)) fail("ndt.step_size must be > 0");
  if (!(p.ndt.solver.transformation_epsilon > 0.0)) fail("ndt.transformation_epsilon must be > 0");
  if (p.ndt.solver.max_iterations < 1) fail("ndt.max_iterations must be >= 1");
  if (p.ndt.voxels.min_points < 3) fail("ndt.min_points_per_voxel must be >= 3");
  if (!(p.ndt.voxels.eigenvalue_ratio > 0.0 && p.ndt.voxels.eigenvalue_ratio <= 1.0))
    fail("ndt.eigenvalue_ratio must be in (0, 1]");
}

}  // namespace canyon
