#include "core/registration/methods.hpp"

#include "core/types/error.hpp"

namespace canyon {

const std::vector<Method>& registered_methods() {
  static const std::vector<Method> methods = {
      {"icp", "point-to-point ICP (Besl and McKay 1992) with a k-d tree", false, TargetKind::kKdTree,
       FactorKind::kPointToPoint},
      {"gicp", "Generalized-ICP (Segal et al. 2009), plane-regularised covariances, k-d tree correspondences",
       true, TargetKind::kKdTree, FactorKind::kGicp},
      {"vgicp", "Voxelized G-ICP (Koide et al. 2021): Gaussian voxel map, 1/7/27 neighbour voxels", true,
       TargetKind::kVoxelMap, FactorKind::kGicp},
  };
  return methods;
}

const Method& find_method(const std::string& name) {
  std::string known;
  for (const auto& m : registered_methods()) {
    if (m.name == name) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw InputError("unknown method '" + name + "' (known: " + known + ")");
}

}  // namespace canyon
