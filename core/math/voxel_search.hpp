#pragma once
// Which target voxels a transformed source point pairs with. VGICP visits 1, 7 or 27 voxels around it; NDT
// has ndt_omp's four modes. KDTREE, PCL's radius search over voxel means within one resolution, is the
// 27-voxel cube with a distance test: a mean within one voxel edge of the point lies in a voxel whose
// coordinates differ from the point's by at most one on every axis, so the cube holds every candidate and
// the test keeps exactly the means the radius search returns.
#include <math.h>

#include "core/math/voxel_key.hpp"

namespace canyon {

enum class NdtSearch : int {
  kKdTree = 0,    // PCL's NDT: voxel means within one resolution of the point
  kDirect26 = 1,  // ndt_omp: the 26 voxels around the point's voxel, not the voxel itself (as ndt_omp does)
  kDirect7 = 2,   // ndt_omp's default: the point's voxel and its 6 face neighbours
  kDirect1 = 3,   // the point's voxel alone
};

struct VoxelSearch {
  NeighborOffsets offsets;
  float max_squared_distance;  // from the moved point to a voxel's mean; INFINITY: no test
};

inline VoxelSearch neighbor_voxel_search(int neighbor_voxels) {
  return VoxelSearch{make_neighbor_offsets(neighbor_voxels), INFINITY};
}

inline VoxelSearch ndt_voxel_search(NdtSearch mode, float resolution) {
  switch (mode) {
    case NdtSearch::kKdTree: return VoxelSearch{make_neighbor_offsets(27), resolution * resolution};
    case NdtSearch::kDirect26: return VoxelSearch{make_neighbor_offsets(27, 1), INFINITY};
    case NdtSearch::kDirect7: return VoxelSearch{make_neighbor_offsets(7), INFINITY};
    case NdtSearch::kDirect1: return VoxelSearch{make_neighbor_offsets(1), INFINITY};
  }
  return VoxelSearch{make_neighbor_offsets(7), INFINITY};
}

}  // namespace canyon
