#pragma once
// A scan cut into its scan lines (rings), the input of every LOAM-family extractor
// (shared/docs/loam-family.md, section A). Each point gets a ring (the driver's `ring` field when the scan
// has one, else the variant's formula on the elevation, A.1) and a relative time s in [0, 1] over the sweep
// (the `time` field when present, else the variant's azimuth rule, A.2); the range filter of A.3 drops
// points first. Within a ring the points keep their input (firing) order.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math/vec.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon::features {

// How a ring index is derived when the scan has no `ring` field (A.1).
enum class RingFormula {
  kLinearRounded,   // loam_velodyne, lio-mapping: int((w - lower) * (rings - 1) / (upper - lower) + 0.5)
  kLinearTruncated  // A-LOAM, F-LOAM: int((w - lower) * (rings - 1) / (upper - lower)), no rounding
};

// How the relative time is derived when the scan has no `time` field (A.2).
enum class TimeRule {
  kAzimuth,     // loam_velodyne / A-LOAM / LeGO-LOAM: start/end orientation with the halfPassed flag
  kFullTurn,    // lio-mapping: the azimuth turned since the first point, over a full turn (A.2 item 4)
  kNone         // F-LOAM: no point times (s = 1 for every point, "at the sweep end")
};

// The nominal elevation fan a ring formula assumes (loam_velodyne's MultiScanMapper presets).
struct LidarFan {
  float lower_deg = -30.67f;
  float upper_deg = 10.67f;
  int rings = 32;
};
// "hdl32e" (-30.67..10.67, 32), "vlp16" (-15..15, 16), "hdl64e" (-24.9..2, 64); InputError otherwise.
LidarFan lidar_fan(const std::string& sensor);

struct ScanLineParams {
  LidarFan fan;
  RingFormula ring_formula = RingFormula::kLinearRounded;
  TimeRule time_rule = TimeRule::kAzimuth;
  bool use_ring_field = true;  // a scan's `ring` field wins over the formula
  bool use_time_field = true;  // a scan's `time` field wins over the azimuth rule
  double scan_period = 0.1;    // seconds; s = time / scan_period, clamped into [0, 1]
  // A.3: points with range < min_range are dropped (3-D range, or the horizontal range sqrt(x^2+y^2) when
  // horizontal_range), and points beyond max_range. NaN/Inf points are always dropped.
  float min_range = 0.01f;
  float max_range = 1e9f;
  bool horizontal_range = false;
};

struct ScanLines {
  std::vector<Vec3f> points;   // ring by ring, ring 0 first
  std::vector<uint16_t> ring;  // per point
  std::vector<float> s;        // per point: relative time in [0, 1]
  std::vector<std::size_t> begin, end;  // per ring r: its points are [begin[r], end[r])
  std::size_t dropped = 0;     // points removed by the range filter or outside every ring
  std::size_t size() const { return points.size(); }
  int rings() const { return int(begin.size()); }
};

// The ring of a point at elevation elevation_deg, or -1 outside [0, fan.rings).
int ring_for_elevation(float elevation_deg, RingFormula formula, const LidarFan& fan);

// Throws InputError (without a file name; the caller adds it) when no ring can be derived: a `ring` field
// with values >= 1024, or no point left after the range filter.
// The points are placed on up to `threads` threads; the result is the same for any count.
ScanLines make_scan_lines(const PointCloud& scan, const ScanLineParams& params, int threads = 1);

}  // namespace canyon::features
