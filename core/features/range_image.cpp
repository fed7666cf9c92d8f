#include "core/features/range_image.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/fast_atan2.hpp"
#include "core/parallel/host_tasks.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr double kPi = M_PI;

bool finite(const Vec3f& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

void check_params(const RangeImageParams& p) {
  if (p.rows < 2 || p.rows > 65535 || p.columns < 1 || p.columns > 65535)
    throw InputError("range image: " + std::to_string(p.rows) + " x " + std::to_string(p.columns) +
                     " pixels (expected 2 to 65535 rows and 1 to 65535 columns)");
  if (!(p.ang_res_x_deg > 0.0f) || !(p.ang_res_y_deg > 0.0f) || !std::isfinite(p.ang_bottom_deg))
    throw InputError("range image: angular resolutions must be positive and the bottom angle finite");
  if (p.ground_rows < 0 || p.ground_rows >= p.rows)
    throw InputError("range image: " + std::to_string(p.ground_rows) + " ground rows for " + std::to_string(p.rows) +
                     " rows (expected 0 to rows - 1)");
  if (!(p.segment_theta_deg > 0.0f && p.segment_theta_deg < 180.0f))
    throw InputError("range image: segment theta " + std::to_string(p.segment_theta_deg) +
                     " deg outside (0, 180)");
  if (!(p.ground_angle_deg >= 0.0f && p.ground_angle_deg < 90.0f) || !(std::fabs(p.mount_angle_deg) < 90.0f))
    throw InputError("range image: ground angle must lie in [0, 90) deg and the mount angle in (-90, 90) deg");
  if (std::isnan(p.min_range)) throw InputError("range image: min_range is NaN");
  if (p.outlier_column_step < 1 || p.ground_column_step < 1 || p.ground_border_columns < 0 ||
      p.row_start_margin < 0 || p.row_end_margin < 0 || p.cluster_points < 1 || p.cluster_min_points < 1 ||
      p.cluster_min_rows < 1)
    throw InputError("range image: column steps, cluster sizes and margins must be positive");
}

// LeGO-LOAM's arithmetic: atan2 in float, "* 180 / M_PI" through double, stored as float.
inline float degrees(float y, float x) { return float(double(std::atan2(y, x) * 180.0f) / kPi); }

// The column before wrapping, or INT_MIN for a non-finite angle.
inline int column_of(const Vec3f& p, const RangeImageParams& params) {
  const float h = degrees(p.x, p.y);
  const double c = -std::round((double(h) - 90.0) / double(params.ang_res_x_deg)) + params.columns / 2;
  if (!(std::fabs(c) < 1e9)) return std::numeric_limits<int>::min();
  int col = int(c) % params.columns;
  return col < 0 ? col + params.columns : col;
}

inline int row_of(const Vec3f& p, const RangeImageParams& params) {
  const float w = degrees(p.z, std::sqrt(p.x * p.x + p.y * p.y));
  const float r = (w + params.ang_bottom_deg) / params.ang_res_y_deg;
  // int() truncates toward zero as LeGO-LOAM's assignment to int: (-1, 0) still gives row 0.
  if (!(r > -1.0f && r < float(params.rows))) return -1;
  return int(r);
}

// atan2 in degrees within kFastAtanErrDeg: core/math/fast_atan2.hpp's 3.5e-7 rad is 2e-5 deg, and the
// conversion adds at most half an ulp of 180 (8e-6 deg); the bound keeps a wide margin over both. The
// projection uses it to find the pixel, and takes LeGO-LOAM's exact expression only for the points whose
// approximate angle lies within the error (plus the exact expression's own float rounding) of a bin edge, so
// the pixels are those of the exact formula.
constexpr float kFastAtanErrDeg = 3e-4f;
constexpr float kExactSlackDeg = 1e-4f;

inline float fast_atan2_deg(float y, float x) { return fast_atan2(y, x) * 57.2957795f; }

class FastPixel {
 public:
  explicit FastPixel(const RangeImageParams& p)
      : p_(p),
        inv_x_(1.0f / p.ang_res_x_deg),
        inv_y_(1.0f / p.ang_res_y_deg),
        margin_x_((kFastAtanErrDeg + kExactSlackDeg) / p.ang_res_x_deg + 1e-5f),
        margin_y_((kFastAtanErrDeg + kExactSlackDeg) / p.ang_res_y_deg + 1e-5f) {}

  int column(const Vec3f& q) const {
    if (!(std::fabs(q.x) + std::fabs(q.y) > 1e-20f)) return column_of(q, p_);
    const float h = fast_atan2_deg(q.x, q.y);
    if (std::fabs(h) > 179.0f) return column_of(q, p_);  // the atan2 seam
    const float u = (h - 90.0f) * inv_x_;                  // the column is -round(u) + columns / 2
    const float f = u - std::floor(u);
    if (std::fabs(f - 0.5f) < margin_x_ || std::fabs(u) > 1e6f) return column_of(q, p_);
    int col = (-int(std::lround(u)) + p_.columns / 2) % p_.columns;
    return col < 0 ? col + p_.columns : col;
  }

  int row(const Vec3f& q) const {
    const float rho = std::sqrt(q.x * q.x + q.y * q.y);
    if (!(rho + std::fabs(q.z) > 1e-20f)) return row_of(q, p_);
    const float u = (fast_atan2_deg(q.z, rho) + p_.ang_bottom_deg) * inv_y_;
    if (std::fabs(u - std::round(u)) < margin_y_) return row_of(q, p_);
    if (!(u > -1.0f && u < float(p_.rows))) return -1;
    return int(u);
  }

 private:
  const RangeImageParams& p_;
  float inv_x_, inv_y_, margin_x_, margin_y_;
};

}  // namespace

RangeImageParams range_image_params(const std::string& sensor) {
  RangeImageParams p;
  if (sensor == "hdl32e") return p;
  if (sensor == "vlp16") {
    p.rows = 16;
    p.ang_res_y_deg = 2.0f;
    p.ang_bottom_deg = float(15.0 + 0.1);
    p.ground_rows = 7;
    return p;
  }
  throw InputError("range image: no row layout for lidar \"" + sensor +
                   "\" (known: hdl32e, vlp16); use ring_field_layout(rows, columns) with scans that carry a "
                   "`ring` field");
}

RangeImageParams ring_field_layout(int rows, int columns) {
  RangeImageParams p;
  p.rows = rows;
  p.columns = columns;
  p.ang_res_x_deg = 360.0f / float(std::max(columns, 1));
  p.elevation_layout = false;
  p.ground_rows = std::min(p.ground_rows, std::max(rows - 1, 0));
  return p;
}

int range_image_row(const Vec3f& p, const RangeImageParams& params) { return finite(p) ? row_of(p, params) : -1; }

int range_image_column(const Vec3f& p, const RangeImageParams& params) {
  if (!finite(p) || params.columns < 1 || !(params.ang_res_x_deg > 0.0f)) return -1;
  const int c = column_of(p, params);
  return c == std::numeric_limits<int>::min() ? -1 : c;
}

void project(const PointCloud& scan, const RangeImageParams& params, RangeImage& image, int threads) {
  check_params(params);
  const bool ring_field = params.use_ring_field && scan.has_ring();
  if (!ring_field && !params.elevation_layout)
    throw InputError(std::string("range image: the scan has no `ring` field") +
                     (scan.has_ring() ? " in use (use_ring_field is off)" : "") +
                     " and the sensor has no known row layout to compute one");
  if (ring_field && scan.ring.size() != scan.size())
    throw InputError("range image: " + std::to_string(scan.ring.size()) + " `ring` values for " +
                     std::to_string(scan.size()) + " points");

  const std::size_t pixels = std::size_t(params.rows) * std::size_t(params.columns);
  image.rows = params.rows;
  image.columns = params.columns;
  image.range.assign(pixels, kNoRange);
  image.points.resize(pixels);
  image.ground.assign(pixels, kNotGround);
  image.label.assign(pixels, 0);
  image.clusters = 0;

  // The pixel of every point in parallel, then the writes in input order so that the last point wins.
  const std::size_t n = scan.size();
  image.pixel_of.resize(n);
  image.range_of.resize(n);
  int32_t* pixel_of = image.pixel_of.data();
  float* range_of = image.range_of.data();
  const Vec3f* pts = scan.points.data();
  const uint16_t* rings = ring_field ? scan.ring.data() : nullptr;
  const float min_range = params.min_range;
  const FastPixel fast(params);
  const std::size_t blocks = block_count(n, threads, 8192);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block span = block(n, blocks, b);
    for (std::size_t k = span.begin; k < span.end; ++k) {
      const Vec3f& p = pts[k];
      pixel_of[k] = -1;
      if (!finite(p)) continue;
      const int row = rings ? (rings[k] < params.rows ? int(rings[k]) : -1) : fast.row(p);
      if (row < 0) continue;
      const int col = fast.column(p);
      if (col < 0) continue;
      const float r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      if (r < min_range) continue;
      pixel_of[k] = int32_t(std::size_t(row) * std::size_t(params.columns) + std::size_t(col));
      range_of[k] = r;
    }
  });
  std::size_t written = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int32_t at = pixel_of[k];
    if (at < 0) continue;
    image.range[std::size_t(at)] = range_of[k];
    image.points[std::size_t(at)] = pts[k];
    ++written;
  }
  image.written = written;
  image.dropped = n - written;
}

void label_ground(RangeImage& image, const RangeImageParams& params) {
  const int cols = image.columns;
  // |alpha - mount| <= limit with alpha = atan2(dz, h), h >= 0, i.e. tan(lo) h <= dz <= tan(hi) h: the exact
  // angle is only computed where the tangent test is within rounding of a bound.
  const double lo_deg = double(params.mount_angle_deg) - params.ground_angle_deg;
  const double hi_deg = double(params.mount_angle_deg) + params.ground_angle_deg;
  const float tan_lo = float(std::tan(lo_deg * kPi / 180.0)), tan_hi = float(std::tan(hi_deg * kPi / 180.0));
  for (int i = 0; i < params.ground_rows; ++i) {
    const std::size_t lower0 = image.index(i, 0), upper0 = image.index(i + 1, 0);
    for (int j = 0; j < cols; ++j) {
      const std::size_t lower = lower0 + std::size_t(j), upper = upper0 + std::size_t(j);
      if (image.range[lower] == kNoRange || image.range[upper] == kNoRange) {
        image.ground[lower] = kGroundUnknown;
        continue;
      }
      const Vec3f d = image.points[upper] - image.points[lower];
      const float h = std::sqrt(d.x * d.x + d.y * d.y);
      const float a = d.z - tan_lo * h, b = tan_hi * h - d.z;
      const float tol = 1e-4f * (std::fabs(d.z) + h);
      bool is_ground;
      if (std::fabs(a) > tol && std::fabs(b) > tol) {
        is_ground = a > 0.0f && b > 0.0f;
      } else {
        const float angle = degrees(d.z, h);
        is_ground = std::fabs(angle - params.mount_angle_deg) <= params.ground_angle_deg;
      }
      if (is_ground) {
        image.ground[lower] = kGround;
        image.ground[upper] = kGround;
      }
    }
  }
  for (std::size_t k = 0; k < image.range.size(); ++k)
    image.label[k] = image.ground[k] == kGround || image.range[k] == kNoRange ? -1 : 0;
}

namespace {

// beta = atan2(d2 sin a, d1 - d2 cos a) > theta, for d1 >= d2 > 0 and theta in (0, 180). With theta < 90 it
// is d1 < d2 (cos a + sin a / tan theta); the exact atan2 is taken only within rounding of that bound.
struct JoinTest {
  float alpha, sin_a, cos_a, k, theta;
  bool fast;
  JoinTest(float alpha_rad, float theta_rad)
      : alpha(alpha_rad), sin_a(std::sin(alpha_rad)), cos_a(std::cos(alpha_rad)), theta(theta_rad) {
    fast = theta_rad < float(kPi / 2) - 1e-3f;
    k = fast ? float(double(cos_a) + double(sin_a) / std::tan(double(theta_rad))) : 0.0f;
  }
  bool operator()(float a, float b) const {
    const float d1 = std::max(a, b), d2 = std::min(a, b);
    if (fast) {
      const float m = d1 - k * d2;
      if (std::fabs(m) > 1e-5f * d1) return m < 0.0f;
    }
    return std::atan2(d2 * sin_a, d1 - d2 * cos_a) > theta;
  }
};

}  // namespace

int segment(RangeImage& image, const RangeImageParams& params) {
  const int rows = image.rows, cols = image.columns;
  const std::size_t pixels = image.range.size();
  image.queue.resize(pixels);
  image.row_seen.assign(std::size_t(rows), 0);
  const float deg = float(kPi / 180.0);
  const JoinTest horizontal(params.ang_res_x_deg * deg, params.segment_theta_deg * deg);
  const JoinTest vertical(params.ang_res_y_deg * deg, params.segment_theta_deg * deg);
  int32_t* label = image.label.data();
  const float* range = image.range.data();
  uint32_t* queue = image.queue.data();
  uint8_t* row_seen = image.row_seen.data();
  int32_t count = 1;  // labelCount

  for (int r0 = 0; r0 < rows; ++r0) {
    for (int c0 = 0; c0 < cols; ++c0) {
      const std::size_t seed = image.index(r0, c0);
      if (label[seed] != 0) continue;
      // labelComponents: the queue holds every pushed pixel (allPushedInd) in push order.
      std::size_t head = 0, tail = 1;
      queue[0] = uint32_t(seed);
      label[seed] = count;
      while (head < tail) {
        const uint32_t from = queue[head++];
        const int fr = int(from / uint32_t(cols)), fc = int(from % uint32_t(cols));
        const float rf = range[from];
        // LeGO-LOAM's neighbour order: (-1, 0), (0, +1), (0, -1), (+1, 0) as (row, column).
        auto visit = [&](int tr, int tc, const JoinTest& join) {
          const std::size_t to = image.index(tr, tc);
          if (label[to] != 0) return;
          if (!join(rf, range[to])) return;
          queue[tail++] = uint32_t(to);
          label[to] = count;
          row_seen[tr] = 1;  // as lineCountFlag: set for pushed pixels only, never for the seed
        };
        if (fr > 0) visit(fr - 1, fc, vertical);
        visit(fr, fc + 1 == cols ? 0 : fc + 1, horizontal);
        visit(fr, fc == 0 ? cols - 1 : fc - 1, horizontal);
        if (fr + 1 < rows) visit(fr + 1, fc, vertical);
      }
      bool valid = tail >= std::size_t(params.cluster_points);
      if (!valid && tail >= std::size_t(params.cluster_min_points)) {
        int lines = 0;
        for (int r = 0; r < rows; ++r) lines += row_seen[r];
        valid = lines >= params.cluster_min_rows;
      }
      std::fill_n(row_seen, rows, uint8_t(0));
      if (valid) {
        ++count;
      } else {
        for (std::size_t q = 0; q < tail; ++q) label[queue[q]] = kOutlierLabel;
      }
    }
  }
  image.clusters = count - 1;
  return image.clusters;
}

SweepOrientation sweep_orientation(const PointCloud& scan) {
  std::size_t first = 0, last = scan.size();
  while (first < scan.size() && !finite(scan.points[first])) ++first;
  if (first == scan.size()) throw InputError("range image: the scan has no finite point");
  while (!finite(scan.points[last - 1])) --last;
  const Vec3f &a = scan.points[first], &b = scan.points[last - 1];
  // segMsg.startOrientation / endOrientation are float32 fields.
  SweepOrientation o;
  o.start = -std::atan2(a.y, a.x);
  o.end = float(-std::atan2(b.y, b.x) + 2 * kPi);
  if (o.end - o.start > 3 * kPi)
    o.end = float(o.end - 2 * kPi);
  else if (o.end - o.start < kPi)
    o.end = float(o.end + 2 * kPi);
  return o;
}

void SegmentedCloud::clear() {
  points.clear();
  ground.clear();
  column.clear();
  row.clear();
  range.clear();
  s.clear();
  row_start.clear();
  row_end.clear();
  outliers.clear();
  ground_pixels = cluster_pixels = 0;
  clusters = 0;
}

void make_segmented_cloud(const RangeImage& image, const RangeImageParams& params, const SweepOrientation& sweep,
                          SegmentedCloud& out, int threads) {
  out.clear();
  const int rows = image.rows, cols = image.columns;
  out.row_start.resize(std::size_t(rows));
  out.row_end.resize(std::size_t(rows));
  out.clusters = image.clusters;
  const std::size_t guess = image.written / 2;
  out.points.reserve(guess);
  out.ground.reserve(guess);
  out.column.reserve(guess);
  out.row.reserve(guess);
  out.range.reserve(guess);
  for (int i = 0; i < rows; ++i) {
    const int first = int(out.points.size());
    out.row_start[std::size_t(i)] = first + params.row_start_margin;
    for (int j = 0; j < cols; ++j) {
      const std::size_t k = image.index(i, j);
      const int32_t label = image.label[k];
      const bool ground = image.ground[k] == kGround;
      if (!(label > 0 || ground)) continue;
      if (label == kOutlierLabel) {
        if (i > params.ground_rows && j % params.outlier_column_step == 0) out.outliers.push_back(image.points[k]);
        continue;
      }
      if (ground) {
        ++out.ground_pixels;
        if (j % params.ground_column_step != 0 && j > params.ground_border_columns &&
            j < cols - params.ground_border_columns)
          continue;
      } else {
        ++out.cluster_pixels;
      }
      out.points.push_back(image.points[k]);
      out.ground.push_back(ground ? 1 : 0);
      out.column.push_back(uint16_t(j));
      out.row.push_back(uint16_t(i));
      out.range.push_back(image.range[k]);
    }
    out.row_end[std::size_t(i)] = int(out.points.size()) - 1 - params.row_end_margin;
  }

  // A.2, LG (featureAssociation.cpp adjustDistortion): one halfPassed flag over the whole segmented cloud in
  // its row-major order, as LeGO-LOAM does; s is clamped into [0, 1].
  const std::size_t n = out.points.size();
  out.s.resize(n);
  float* s = out.s.data();
  const Vec3f* pts = out.points.data();
  const std::size_t blocks = block_count(n, threads, 8192);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block span = block(n, blocks, b);
    for (std::size_t k = span.begin; k < span.end; ++k) s[k] = -std::atan2(pts[k].y, pts[k].x);
  });
  const float start = sweep.start, end = sweep.end, diff = end - start;
  bool half_passed = false;
  for (std::size_t k = 0; k < n; ++k) {
    float ori = s[k];
    if (!half_passed) {
      if (ori < start - kPi / 2)
        ori = float(ori + 2 * kPi);
      else if (ori > start + kPi * 3 / 2)
        ori = float(ori - 2 * kPi);
      if (ori - start > kPi) half_passed = true;
    } else {
      ori = float(ori + 2 * kPi);
      if (ori < end - kPi * 3 / 2)
        ori = float(ori + 2 * kPi);
      else if (ori > end + kPi / 2)
        ori = float(ori - 2 * kPi);
    }
    s[k] = std::clamp((ori - start) / diff, 0.0f, 1.0f);
  }
}

void segment_scan(const PointCloud& scan, const RangeImageParams& params, RangeImage& image, SegmentedCloud& out,
                  int threads) {
  const SweepOrientation sweep = sweep_orientation(scan);
  project(scan, params, image, threads);
  label_ground(image, params);
  segment(image, params);
  make_segmented_cloud(image, params, sweep, out, threads);
}

}  // namespace canyon::features
