#include "core/registration/methods.hpp"

#include <algorithm>

#include "core/backend/backend_names.hpp"
#include "core/types/error.hpp"

namespace canyon {

const std::vector<Method>& registered_methods() {
  const std::vector<std::string> all = concrete_backend_names();
  const std::vector<std::string> gauss_newton = {"covariance", "max_correspondence_distance", "robust_kernel", "solver"};
  static const std::vector<Method> methods = {
      {"icp", "ICP", "point-to-point ICP (Besl and McKay 1992) with a k-d tree", false, TargetKind::kKdTree,
       FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"max_correspondence_distance", "robust_kernel", "solver"}, all},
      {"gicp", "G-ICP, FastGICP",
       "Generalized-ICP (Segal et al. 2009), plane-regularised covariances, k-d tree correspondences", true,
       TargetKind::kKdTree, FactorKind::kGicp, SolverKind::kGaussNewton, NdtSearch::kDirect7, gauss_newton, all},
      {"vgicp", "FastVGICP, FastVGICP-CUDA (cuda backend)",
       "Voxelized G-ICP (Koide et al. 2021): Gaussian voxel map, 1/7/27 neighbour voxels", true,
       TargetKind::kVoxelMap, FactorKind::kGicp, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"covariance", "voxel_resolution", "neighbor_voxels", "robust_kernel", "solver"}, all},
      {"ndt", "NDT (PCL)",
       "NDT (Magnusson 2009) as PCL 1.13 runs it: voxel normal distributions, Newton with More-Thuente line "
       "search, voxel means within one resolution (KDTREE)",
       false, TargetKind::kNdtVoxelMap, FactorKind::kNdt, SolverKind::kNdtNewton, NdtSearch::kKdTree,
       {"voxel_resolution", "ndt"}, all},
      {"ndt-omp", "NDT-OMP",
       "NDT as ndt_omp runs it (Koide): PCL's score and solver, direct neighbour voxels (DIRECT7 by default; "
       "ndt.search: kdtree, direct26, direct7, direct1)",
       false, TargetKind::kNdtVoxelMap, FactorKind::kNdt, SolverKind::kNdtNewton, NdtSearch::kDirect7,
       {"voxel_resolution", "ndt"}, all},
      {"loam", "LOAM", "LOAM (Zhang and Singh 2014) as laboshinl/loam_velodyne runs it: occluded and parallel points "
       "rejected, scan-to-scan odometry with the LOAM weights and deskew, mapping every 2nd frame on 50 m cubes",
       false, TargetKind::kKdTree, FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"loam"}, {"cpu"}, MethodFamily::kFeatureWise},
      {"aloam", "A-LOAM", "A-LOAM (HKUST): no point rejection, no deskew, Huber 0.1 in odometry and mapping, "
       "5x5x3 cube sub-map every frame",
       false, TargetKind::kKdTree, FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"loam"}, {"cpu"}, MethodFamily::kFeatureWise},
      {"floam", "F-LOAM", "F-LOAM (Wang et al. 2021): edges and surfaces matched straight to a +-100 m map from a "
       "constant-velocity prediction, no scan-to-scan stage",
       false, TargetKind::kKdTree, FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"loam"}, {"cpu"}, MethodFamily::kFeatureWise},
      {"legoloam", "LeGO-LOAM",
       "LeGO-LOAM (Shan and Englot 2018) without loop closure: range-image ground and segmentation, two-step "
       "odometry (ground: roll, pitch, z; edges: yaw, x, y), mapping on keyframes every 0.3 m within 50 m",
       false, TargetKind::kKdTree, FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"loam"}, {"cpu"}, MethodFamily::kFeatureWise},
      {"liomapping", "LIO-Mapping",
       "LIO-Mapping's LiDAR front end (Ye et al. 2019: 8 sub-regions, its rejection tests and clock) feeding "
       "LOAM's odometry and mapping, without an IMU as the paper ran it",
       false, TargetKind::kKdTree, FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"loam"}, {"cpu"}, MethodFamily::kFeatureWise},
      {"aloam-lio", "Fig. 6 (A-LOAM with LIO-Mapping's features)",
       "A-LOAM's odometry and mapping on LIO-Mapping's feature extraction, the paper's test of A-LOAM's missing "
       "outlier rejection",
       false, TargetKind::kKdTree, FactorKind::kPointToPoint, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"loam"}, {"cpu"}, MethodFamily::kFeatureWise},
      {"hybrid", "Sec. V's proposal: coarse feature-wise, fine point-wise",
       "VGICP against a local map of keyframes, with deskew and Huber 0.3; a frame that fails or is degenerate "
       "from the constant-velocity guess is predicted again by A-LOAM's scan-to-scan odometry on LIO-Mapping's "
       "features and refined from there",
       true, TargetKind::kVoxelMap, FactorKind::kGicp, SolverKind::kGaussNewton, NdtSearch::kDirect7,
       {"covariance", "voxel_resolution", "neighbor_voxels", "robust_kernel", "solver", "loam"}, all,
       MethodFamily::kPointWise, "aloam-lio",
       R"({"scan_to_model": true, "deskew": true, "robust_kernel": {"type": "huber", "scale": 0.3}})"},
  };
  return methods;
}

const Method& find_method(const std::string& name) {
  for (const auto& m : registered_methods()) {
    if (m.name == name) return m;
  }
  throw InputError("unknown method '" + name + "' (known: " + method_list() + ")");
}

bool is_point_wise(const Method& method) { return method.family == MethodFamily::kPointWise; }

std::vector<std::string> method_names() {
  std::vector<std::string> out;
  for (const auto& m : registered_methods()) out.push_back(m.name);
  return out;
}

bool runs_on(const Method& method, const std::string& backend) {
  return std::find(method.backends.begin(), method.backends.end(), backend) != method.backends.end();
}

std::string method_list() {
  std::string out;
  for (const auto& m : registered_methods()) out += (out.empty() ? "" : ", ") + m.name;
  return out;
}

}  // namespace canyon
