#pragma once
// The LOAM variants as parameter sets of one feature odometry (core/odometry/feature_odometry.hpp), with
// their originals' HDL-32E defaults from shared/docs/loam-family.md section E. Each NOTE of the spec is a
// choice here: the original's behaviour by default, the corrected one with loam.fixed.
#include <string>

#include "core/features/feature_extraction.hpp"
#include "core/features/feature_matchers.hpp"
#include "core/features/lego_features.hpp"
#include "core/features/scan_lines.hpp"
#include "core/mapping/feature_map.hpp"
#include "core/mapping/keyframe_map.hpp"
#include "core/odometry/params.hpp"
#include "core/registration/feature_solver.hpp"

namespace canyon {

struct FeatureVariant {
  features::ScanLineParams lines;
  features::ExtractionParams extraction;
  // LeGO-LOAM's front end instead: range image, ground, segmentation, range-curvature features.
  bool range_image = false;
  features::RangeImageParams image;
  features::LegoFeatureParams lego;

  // Scan-to-scan odometry against the last frame's less-sharp and less-flat clouds (C.1, C.2).
  bool scan_to_scan = true;
  // loam_velodyne: each point is moved by the motion interpolated to its time (TransformToStart), and the
  // last clouds are moved to the sweep's end before they become the reference (TransformToEnd).
  bool deskew = false;
  features::ScanMatchParams scan_match;
  FeatureSolverParams odometry;
  // LeGO-LOAM: flats against the last less-flat cloud for roll, pitch and z, then edges against the last
  // less-sharp cloud for yaw, x and y, each with `odometry`'s schedule.
  bool two_step_odometry = false;
  std::size_t min_last_corners = 10, min_last_surfaces = 100;
  // loam_velodyne accumulates the odometry with yaw and forward translation scaled by 1.05 (C.2 NOTE).
  double accumulation_gain = 1.0;

  // Scan-to-map (C.3, C.4): the feature map (loam_velodyne's and A-LOAM's cubes, F-LOAM's box), or
  // LeGO-LOAM's keyframes, merged into a local map at each mapping run.
  bool keyframe_map = false;
  mapping::KeyframeMapParams keyframes;
  double mapping_interval = 0.0;  // s: LeGO-LOAM maps only when 0.3 s have passed since its last mapping
  mapping::FeatureMapParams map;
  float stack_corner_leaf = 0.2f, stack_surface_leaf = 0.4f;  // the scan's map-bound points
  bool stack_less = true;  // the less-sharp / less-flat clouds go to the map (false: sharp / flat)
  int mapping_every = 1;   // loam_velodyne maps every 2nd frame after the first
  features::MapMatchParams map_match;
  FeatureSolverParams mapping;
  // F-LOAM: the outer (association) loops start at this count after the first frame and drop by one
  // per frame to mapping_outer_min; 0 keeps mapping.max_iterations.
  int mapping_outer_start = 0, mapping_outer_min = 0;
  std::size_t min_map_corners = 10, min_map_surfaces = 50;
  int startup_frames = 0;
};

// The variant of a feature-wise method ("loam", "aloam", "floam"); InputError for another name.
FeatureVariant feature_variant(const std::string& method, const LoamParams& params);

}  // namespace canyon
