#include "core/odometry/feature_variant.hpp"

#include "core/types/error.hpp"

namespace canyon {
namespace {

// laboshinl/loam_velodyne: B.3 rejection, LOAM weights, deskew from the odometry, mapping every 2nd frame
// on 50 m cubes (5x5x5 with the field-of-view test).
FeatureVariant loam_velodyne(const LoamParams& p) {
  FeatureVariant v;
  v.lines.ring_formula = features::RingFormula::kLinearRounded;
  v.lines.min_range = 0.01f;
  v.extraction.split = features::RegionSplit::kLoam;
  v.deskew = p.deskew;
  v.scan_match.fixed_forward_bound = p.fixed;
  v.odometry.max_iterations = 25;
  v.odometry.reassociate_every = 5;
  v.odometry.cost = {FeatureWeighting::kLoam, 1.8f, 0.0f};
  v.odometry.weights_from_iteration = 5;
  v.odometry.step_scale = 0.05;
  v.odometry.degeneracy_threshold = 10.0;
  v.odometry.rotation_epsilon_deg = 0.1;
  v.odometry.translation_epsilon = 0.001;
  v.odometry.min_correspondences = 10;
  v.accumulation_gain = p.fixed ? 1.0 : 1.05;
  v.map.window = mapping::MapWindow::kCubes;
  v.map.half_extent[0] = v.map.half_extent[1] = v.map.half_extent[2] = 2;
  v.map.fov_test = true;
  v.mapping_every = 2;
  v.mapping.max_iterations = 10;
  v.mapping.reassociate_every = 1;
  v.mapping.cost = {FeatureWeighting::kLoam, 0.9f, 0.0f};
  v.mapping.degeneracy_threshold = 100.0;
  v.mapping.rotation_epsilon_deg = 0.05;
  v.mapping.translation_epsilon = 0.0005;
  v.mapping.min_correspondences = 50;
  v.min_map_surfaces = 100;
  return v;
}

// HKUST A-LOAM: no rejection, curvature over the whole cloud, no deskew, Ceres 2 x 4 with Huber 0.1,
// 5x5x3 cubes, every frame.
FeatureVariant aloam(const LoamParams& p) {
  FeatureVariant v;
  v.lines.ring_formula = features::RingFormula::kLinearTruncated;
  v.lines.min_range = 0.3f;
  v.extraction.split = features::RegionSplit::kAloam;
  v.extraction.reject_occluded = v.extraction.reject_parallel = false;
  v.extraction.flat_break_before_mask = !p.fixed;
  v.scan_match.fixed_forward_bound = true;  // A-LOAM's forward walk is bounded by the reference
  v.odometry.max_iterations = 8;
  v.odometry.reassociate_every = 4;
  v.odometry.cost = {FeatureWeighting::kHuber, 0.0f, 0.1f};
  v.odometry.min_correspondences = 10;
  v.map.window = mapping::MapWindow::kCubes;
  v.map.half_extent[0] = v.map.half_extent[1] = 2;
  v.map.half_extent[2] = 1;
  v.mapping.max_iterations = 8;
  v.mapping.reassociate_every = 4;
  v.mapping.cost = {FeatureWeighting::kHuber, 0.0f, 0.1f};
  v.mapping.min_correspondences = 10;
  return v;
}

// wh200720041/F-LOAM: edges and "everything else" surfaces, no scan-to-scan stage, constant-velocity
// prediction, one map cropped to +-100 m, outer loops 12 -> 2.
FeatureVariant floam(const LoamParams& p) {
  FeatureVariant v;
  v.lines.ring_formula = features::RingFormula::kLinearTruncated;
  v.lines.time_rule = features::TimeRule::kNone;
  v.lines.use_time_field = false;
  v.lines.horizontal_range = true;
  v.lines.min_range = 2.0f;
  v.lines.max_range = 60.0f;
  v.extraction.split = features::RegionSplit::kFloam;
  v.extraction.reject_occluded = v.extraction.reject_parallel = false;
  v.extraction.surfaces_are_the_rest = true;
  v.extraction.min_ring_points = 131;
  v.extraction.less_flat_leaf = 0.0f;
  v.scan_to_scan = false;
  v.map.window = mapping::MapWindow::kBox;
  v.map.box_half = 100.0f;
  v.map.corner_leaf = p.floam_map_resolution;
  v.map.surface_leaf = 2.0f * p.floam_map_resolution;
  v.stack_corner_leaf = v.map.corner_leaf;
  v.stack_surface_leaf = v.map.surface_leaf;
  v.mapping.max_iterations = 8;
  v.mapping.reassociate_every = 4;
  v.mapping.cost = {FeatureWeighting::kHuber, 0.0f, 0.1f};
  v.mapping.min_correspondences = 10;
  v.mapping_outer_start = 12;
  v.mapping_outer_min = 2;
  return v;
}

// hyye/lio-mapping's LiDAR front end (no IMU exists in these drives): rounded rings, the full-turn clock,
// no range filter, 8 sub-regions, B.3 as its PrepareRing (test 2 skipped after either occlusion branch).
void lio_front_end(FeatureVariant& v) {
  v.lines.ring_formula = features::RingFormula::kLinearRounded;
  v.lines.time_rule = features::TimeRule::kFullTurn;
  v.lines.min_range = 0.0f;
  v.extraction = features::ExtractionParams{};
  v.extraction.regions = 8;
  v.extraction.split = features::RegionSplit::kLoam;
  v.extraction.parallel_after_far_mask = false;
}

// lio-mapping as the paper ran it on LiDAR alone: its front end feeding LOAM's odometry and mapping, with
// its default deskew = false.
FeatureVariant liomapping(const LoamParams& p) {
  FeatureVariant v = loam_velodyne(p);
  lio_front_end(v);
  v.deskew = false;
  return v;
}

// The paper's Fig. 6 experiment: A-LOAM's odometry and mapping on lio-mapping's features, which reject
// occluded and parallel points where A-LOAM's own extraction does not.
FeatureVariant aloam_with_lio_features(const LoamParams& p) {
  FeatureVariant v = aloam(p);
  lio_front_end(v);
  return v;
}

// RobustFieldAutonomyLab/LeGO-LOAM without loop closure and iSAM2 (off in the paper's configuration):
// range-image segmentation, edges from non-ground and flats from ground points, the two-step odometry
// with loam_velodyne's weights and deskew, mapping on keyframes every 0.3 m within 50 m at most every 0.3 s.
FeatureVariant legoloam(const LoamParams& p) {
  FeatureVariant v = loam_velodyne(p);
  v.range_image = true;
  v.image = p.lidar == "hdl64e" ? features::ring_field_layout(64, 1800) : features::range_image_params(p.lidar);
  v.lego.flat_break_before_mask = !p.fixed;
  v.two_step_odometry = true;
  v.accumulation_gain = 1.0;
  v.keyframe_map = true;
  v.mapping_every = 1;
  v.mapping_interval = 0.3;
  v.map.corner_leaf = 0.2f;
  v.map.surface_leaf = 0.4f;
  v.min_map_surfaces = 100;
  return v;
}

}  // namespace

FeatureVariant feature_variant(const std::string& method, const LoamParams& params) {
  FeatureVariant v;
  if (method == "loam") {
    v = loam_velodyne(params);
  } else if (method == "aloam") {
    v = aloam(params);
  } else if (method == "floam") {
    v = floam(params);
  } else if (method == "liomapping") {
    v = liomapping(params);
  } else if (method == "aloam-lio") {
    v = aloam_with_lio_features(params);
  } else if (method == "legoloam") {
    v = legoloam(params);
  } else {
    throw InputError("'" + method + "' is not a feature-wise method (loam, aloam, floam, liomapping, aloam-lio, legoloam)");
  }
  v.lines.fan = features::lidar_fan(params.lidar);
  // NOTE A.1: the originals derive rings from the elevation even where the driver gives them, and the
  // truncating formulas put the HDL-32E's nominal angles on bin edges; fixed takes the ring field.
  v.lines.use_ring_field = params.fixed;
  v.startup_frames = params.startup_frames;
  return v;
}

}  // namespace canyon
