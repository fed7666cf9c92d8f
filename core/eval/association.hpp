#pragma once
// Timestamp association of a reference and an estimate (evo's sync.associate_trajectories). Each stamp
// of the shorter trajectory (the estimate when both are equally long) is matched to the nearest stamp
// of the longer one, the estimate's stamps shifted by `offset`; the match is kept when it is within
// max_diff. Several stamps may match the same partner; matches keep the shorter trajectory's order.
#include <cstddef>
#include <vector>

#include "core/types/trajectory.hpp"

namespace canyon::eval {

struct AssociationOptions {
  double max_diff = 0.01;  // seconds, evo's --t_max_diff default
  double offset = 0.0;     // seconds added to the estimate's stamps, evo's --t_offset
};

struct Association {
  std::vector<std::size_t> reference_indices;
  std::vector<std::size_t> estimate_indices;
  std::size_t size() const { return reference_indices.size(); }
};

// Throws InputError when no stamp matches.
Association associate(const std::vector<double>& reference_stamps, const std::vector<double>& estimate_stamps,
                      const AssociationOptions& options = {});

// The poses (and stamps) at `indices`, in that order.
Trajectory select_poses(const Trajectory& trajectory, const std::vector<std::size_t>& indices);

}  // namespace canyon::eval
