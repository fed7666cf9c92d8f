// Bad input, one row per case (issue 15): every file is generated here, and each row states what canyon does
// with it. "error": an InputError naming the file and the problem. "cleaned": the file reads, with the
// documented repair counted (NaN/Inf and (0,0,0) points dropped, rotations replaced by the nearest one).
// "unusable": a scan that reads but cannot be registered, which the odometry refuses with an InputError or
// passes with a verdict that is not ok, and never with a non-finite pose.
#include <gtest/gtest.h>
#include <lzf.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/odometry/frame_health.hpp"
#include "core/odometry/odometry.hpp"
#include "core/types/error.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

enum class Input { kScan, kKitti, kTum };
enum class Outcome { kError, kCleaned, kUnusable };

struct Row {
  std::string name;
  Input input;
  std::string file;
  std::function<std::string()> bytes;
  Outcome outcome;
  // error: in the message; cleaned: in the warning on stderr (empty: no warning); unusable: in the
  // odometry's InputError or in the second frame's health reason.
  std::string problem;
  std::size_t kept = 0;                 // cleaned: points or poses read
  std::size_t nonfinite = 0, zero = 0;  // scans: points dropped on reading
  OdometryParams params = {};           // unusable: the odometry that tries the scan (gicp by default)
  std::function<void(const PointCloud&, const Trajectory&)> check = {};  // the row's own checks
};

void PrintTo(const Row& row, std::ostream* os) { *os << row.name; }

// ---- file contents, written byte by byte ----

std::string pcd(const std::string& fields, const std::string& sizes, const std::string& types, std::size_t points,
                const std::string& data) {
  std::string counts;
  for (char c : fields) counts += c == ' ' ? " 1" : "";
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT 1" + counts + "\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

std::string xyzi(std::size_t points, const std::string& data) {
  return pcd("x y z intensity", "4 4 4 4", "F F F F", points, data);
}

std::string floats(std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) test::put(out, 1.0f + float(i));
  return out;
}

std::string lzf_block(const std::string& raw, std::size_t keep_bytes) {
  std::string stream(raw.size() * 2 + 16, '\0');
  const unsigned c = lzf_compress(raw.data(), unsigned(raw.size()), stream.data(), unsigned(stream.size()));
  std::string out;
  test::put(out, uint32_t(c));
  test::put(out, uint32_t(raw.size()));
  return out + stream.substr(0, std::min<std::size_t>(c, keep_bytes));
}

std::string binary_xyz(const std::vector<Vec3f>& points) {
  std::string out = pcd("x y z", "4 4 4", "F F F", points.size(), "binary");
  for (const Vec3f& p : points) {
    test::put(out, p.x);
    test::put(out, p.y);
    test::put(out, p.z);
  }
  return out;
}

std::string ascii_xyz(const std::vector<Vec3f>& points) {
  std::string out = pcd("x y z", "4 4 4", "F F F", points.size(), "ascii");
  char line[96];
  for (const Vec3f& p : points) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x, p.y, p.z);
    out += line;
  }
  return out;
}

// `values` (one text per point) as a fourth field beside x y z.
std::string with_field(const std::string& name, const std::string& size, const std::string& type,
                       const std::vector<std::string>& values) {
  std::string out = pcd("x y z " + name, "4 4 4 " + size, "F F F " + type, values.size(), "ascii");
  for (std::size_t i = 0; i < values.size(); ++i) out += std::to_string(i + 1) + " 2 3 " + values[i] + "\n";
  return out;
}

std::vector<Vec3f> random_points(std::size_t n, Vec3f offset = {0, 0, 0}, uint32_t seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  std::vector<Vec3f> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back({offset.x + u(rng), offset.y + u(rng), offset.z + 2.0f + u(rng) / 10});
  return out;
}

std::vector<Vec3f> line_points() {
  std::vector<Vec3f> out;
  for (int i = 0; i < 600; ++i) out.push_back({-90.0f + 0.3f * float(i), 5.0f, 0.0f});
  return out;
}

std::vector<Vec3f> plane_points() {
  std::vector<Vec3f> out;
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 80; ++j) out.push_back({-20.0f + 0.5f * float(i), -20.0f + 0.5f * float(j), -1.8f});
  return out;
}

// A line of points whose ring, 70000, saturates to 65535 on reading.
std::string rings_out_of_range() {
  std::string out = pcd("x y z ring", "4 4 4 4", "F F F U", 600, "ascii");
  for (const Vec3f& p : line_points()) out += std::to_string(p.x) + " 5 0 70000\n";
  return out;
}

// The identity rotation sheared by `shear` in both off-diagonal entries of its top-left 2x2: R^T R differs from I
// by 2 * shear (a skew-symmetric change would stay orthonormal to first order).
std::string kitti_line(double shear, double tx) {
  char line[200];
  std::snprintf(line, sizeof line, "1 %.9g 0 %.9g %.9g 1 0 0 0 0 1 0\n", shear, tx, shear);
  return line;
}

const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
const std::string kTumPose = " 1 2 3 0 0 0 1\n";
const std::string kPlyXyz = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";

// ---- the table ----

Row error(std::string name, Input input, std::string file, std::function<std::string()> bytes, std::string problem) {
  return {std::move(name), input, std::move(file), std::move(bytes), Outcome::kError, std::move(problem)};
}

Row cleaned(std::string name, Input input, std::string file, std::function<std::string()> bytes, std::size_t kept,
            std::size_t nonfinite = 0, std::size_t zero = 0, std::string warning = "") {
  return {std::move(name), input, std::move(file), std::move(bytes), Outcome::kCleaned, std::move(warning), kept,
          nonfinite, zero};
}

Row unusable(std::string name, std::function<std::string()> bytes, std::string problem, std::size_t zero = 0) {
  return {std::move(name), Input::kScan, "scan.pcd", std::move(bytes), Outcome::kUnusable, std::move(problem), 0, 0,
          zero};
}

Row with_check(Row row, std::function<void(const PointCloud&, const Trajectory&)> check) {
  row.check = std::move(check);
  return row;
}

Row with_params(Row row, const std::function<void(OdometryParams&)>& set) {
  set(row.params);
  return row;
}

std::vector<Row> scan_rows() {
  const Input s = Input::kScan;
  return {
      // truncated files and headers
      error("pcd_ascii_truncated", s, "a.pcd", [] { return xyzi(3, "ascii") + "1 2 3 4\n5 6 7 8\n"; },
            "truncated: expected 3 points, found 2"),
      error("pcd_binary_truncated", s, "b.pcd", [] { return xyzi(10, "binary") + floats(37); },
            "truncated: expected 160 bytes of point data, found 148"),
      error("pcd_compressed_truncated_stream", s, "c.pcd",
            [] { return xyzi(10, "binary_compressed") + lzf_block(floats(40), 20); },
            "bytes of compressed point data, found 20"),
      error("pcd_compressed_truncated_sizes", s, "c.pcd", [] { return xyzi(10, "binary_compressed") + "abc"; },
            "truncated: expected 8 bytes of binary_compressed sizes, found 3"),
      error("pcd_header_cut_between_lines", s, "h.pcd", [] { return std::string("VERSION 0.7\nFIELDS x y z\n"); },
            "the header has no DATA line"),
      error("pcd_header_cut_inside_data_line", s, "h.pcd",
            [] {
              const std::string h = xyzi(10, "binary");
              return h.substr(0, h.size() - 5);
            },
            "truncated: the file ends inside the header"),
      error("ply_header_cut_inside_a_line", s, "h.ply",
            [] { return "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty flo"; },
            "truncated: the file ends inside the header"),
      error("ply_binary_truncated", s, "p.ply",
            [] { return "ply\nformat binary_little_endian 1.0\n" + kPlyXyz + "end_header\n" + floats(5); },
            "truncated: expected 24 bytes of point data, found 20"),
      error("ply_ascii_truncated", s, "p.ply",
            [] { return "ply\nformat ascii 1.0\n" + kPlyXyz + "end_header\n1 2 3\n"; },
            "truncated: expected 2 points, found 1"),
      error("kitti_bin_not_a_multiple_of_16", s, "000000.bin", [] { return floats(13); },
            "size 52 bytes is not a multiple of 16"),
      error("kitti_bin_empty", s, "000001.bin", [] { return std::string(); }, "empty file"),
      // sizes that overflow or that the data cannot hold
      error("pcd_width_times_height_overflows", s, "o.pcd",
            [] {
              return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4294967296\n"
                     "HEIGHT 4294967296\nDATA binary\n" + floats(3);
            },
            "WIDTH * HEIGHT overflows"),
      error("pcd_points_past_the_data", s, "o.pcd", [] { return xyzi(1000, "binary") + floats(8); },
            "truncated: expected 16000 bytes of point data, found 32"),
      error("pcd_points_2_pow_64_minus_1", s, "o.pcd",
            [] {
              return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                     "POINTS 18446744073709551615\nDATA binary\n" + floats(3);
            },
            "POINTS 18446744073709551615 is too large"),
      error("pcd_ascii_points_2_pow_64_minus_1_by_height", s, "o.pcd",
            [] {
              return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
                     "HEIGHT 18446744073709551615\nDATA ascii\n1 2 3\n";
            },
            "is too large"),
      error("pcd_points_2_pow_64", s, "o.pcd",
            [] {
              return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 18446744073709551616\n"
                     "HEIGHT 1\nDATA binary\n";
            },
            "WIDTH must be one non-negative integer"),
      error("pcd_compressed_points_past_the_data", s, "o.pcd",
            [] { return xyzi(100'000'000, "binary_compressed") + lzf_block(floats(40), 1000); },
            "decompresses to 160 bytes, but the header's fields need 1600000000"),
      error("ply_vertex_count_2_pow_64_minus_1", s, "o.ply",
            [] {
              return "ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n" + floats(6);
            },
            "count 18446744073709551615 is too large"),
      // types and fields
      error("pcd_unknown_type", s, "t.pcd", [] { return pcd("x y z", "4 4 4", "F F X", 1, "binary") + floats(3); },
            "unknown TYPE 'X'"),
      error("pcd_unknown_size", s, "t.pcd", [] { return pcd("x y z", "4 4 16", "F F F", 1, "binary") + floats(6); },
            "TYPE F with SIZE 16 is not supported"),
      error("pcd_size_not_a_number", s, "t.pcd", [] { return pcd("x y z", "4 4 four", "F F F", 1, "binary"); },
            "SIZE 'four' is not a number"),
      error("ply_unknown_type", s, "t.ply",
            [] { return "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n1\n"; },
            "unknown property type 'float128'"),
      error("pcd_missing_z", s, "m.pcd", [] { return pcd("x y intensity", "4 4 4", "F F F", 1, "binary") + floats(3); },
            "no 'z' field (fields: x y intensity)"),
      error("ply_missing_x", s, "m.ply",
            [] { return "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nproperty float z\nend_header\n1 2\n"; },
            "no 'x' field"),
      error("kitti_bin_missing_file", s, "absent.bin", nullptr, "no such file"),
      cleaned("pcd_xyz_float64", s, "f8.pcd",
              [] { return pcd("x y z", "8 8 8", "F F F", 2, "ascii") + "1.5 -2.25 1e3\n4 5 6\n"; }, 2),
      cleaned("pcd_xyz_float64_beyond_float_range", s, "f8.pcd",
              [] { return pcd("x y z", "8 8 8", "F F F", 2, "ascii") + "1e300 0 1\n4 5 6\n"; }, 1, 1, 0,
              "dropped 1 of 2 points (1 NaN/Inf, 0 at (0,0,0))"),
      with_check(cleaned("pcd_xyz_integers", s, "i.pcd",
                         [] { return pcd("x y z", "4 2 8", "I U U", 2, "ascii") + "-7 65535 1\n3 0 18446744073709551615\n"; },
                         2),
                 [](const PointCloud& c, const Trajectory&) {
                   EXPECT_EQ(c.points[0].x, -7.0f);
                   EXPECT_EQ(c.points[0].y, 65535.0f);
                   EXPECT_EQ(c.points[1].z, 18446744073709551615.0f);
                 }),
      // unusable points
      cleaned("pcd_binary_nan_and_inf_points", s, "n.pcd",
              [] { return binary_xyz({{1, 2, 3}, {kNan, 0, 0}, {0, kInf, 0}, {0, 0, -kInf}, {4, 5, 6}}); }, 2, 3, 0,
              "dropped 3 of 5 points (3 NaN/Inf, 0 at (0,0,0))"),
      cleaned("pcd_ascii_nan_and_inf_points", s, "n.pcd",
              [] { return pcd("x y z", "4 4 4", "F F F", 4, "ascii") + "nan 1 2\n1 inf 2\n1 2 -inf\n1 2 3\n"; }, 1, 3, 0,
              "dropped 3 of 4 points (3 NaN/Inf, 0 at (0,0,0))"),
      cleaned("ply_ascii_nan_points", s, "n.ply",
              [] { return "ply\nformat ascii 1.0\n" + kPlyXyz + "end_header\nnan nan nan\n1 2 3\n"; }, 1, 1, 0,
              "dropped 1 of 2 points (1 NaN/Inf, 0 at (0,0,0))"),
      cleaned("kitti_bin_nan_points", s, "000002.bin",
              [] {
                std::string out = floats(4);
                for (float v : {kNan, 1.0f, 2.0f, 3.0f}) test::put(out, v);
                return out;
              },
              1, 1, 0, "dropped 1 of 2 points (1 NaN/Inf, 0 at (0,0,0))"),
      cleaned("pcd_all_points_at_the_origin", s, "z.pcd", [] { return binary_xyz(std::vector<Vec3f>(50)); }, 0, 0, 50,
              "dropped 50 of 50 points (0 NaN/Inf, 50 at (0,0,0))"),
      // per-point times and rings
      with_check(cleaned("time_nan_is_kept", s, "t.pcd", [] { return with_field("time", "4", "F", {"0", "nan", "0.05"}); },
                         3),
                 [](const PointCloud& c, const Trajectory&) {
                   ASSERT_EQ(c.time.size(), 3u);
                   EXPECT_TRUE(std::isnan(c.time[1]));  // deskew leaves such a point as measured
                   EXPECT_EQ(c.time[2], 0.05f);
                 }),
      error("time_span_absurd_float", s, "t.pcd", [] { return with_field("time", "8", "F", {"0", "1e30"}); },
            "per-point times span 1e+30 s, more than the 1e+06 s any scan can last"),
      error("time_span_absurd_integer", s, "t.pcd",
            [] { return with_field("timestamp", "8", "U", {"0", "18446744073709551615"}); }, "per-point times span"),
      with_check(cleaned("time_clock_readings_become_offsets", s, "t.pcd",
                         [] { return with_field("time_stamp", "8", "F", {"1700000000.25", "1700000000.5"}); }, 2),
                 [](const PointCloud& c, const Trajectory&) {
                   EXPECT_EQ(c.time, (std::vector<float>{0.0f, 0.25f}));
                 }),
      with_check(cleaned("ring_out_of_range_saturates", s, "r.pcd",
                         [] { return with_field("ring", "4", "I", {"70000", "-5", "31"}); }, 3),
                 [](const PointCloud& c, const Trajectory&) {
                   EXPECT_EQ(c.ring, (std::vector<uint16_t>{65535, 0, 31}));
                 }),
      // scans that read but cannot be registered
      unusable("scan_empty", [] { return ascii_xyz({}); }, "scan has 0 points"),
      unusable("scan_one_point", [] { return ascii_xyz(random_points(1)); }, "scan has 1 points"),
      unusable("scan_three_points", [] { return ascii_xyz(random_points(3)); }, "scan has 3 points"),
      unusable("scan_ten_points", [] { return ascii_xyz(random_points(10)); }, "translation weakly constrained"),
      unusable("scan_all_points_identical", [] { return ascii_xyz(std::vector<Vec3f>(1000, {5, 3, 1})); },
               "scan has 1 points after range filter and downsampling (1000 before)"),
      unusable("scan_all_points_at_the_origin", [] { return binary_xyz(std::vector<Vec3f>(1000)); }, "scan has 0 points",
               1000),
      unusable("scan_collinear", [] { return ascii_xyz(line_points()); }, "translation weakly constrained"),
      unusable("scan_coplanar", [] { return ascii_xyz(plane_points()); }, "translation weakly constrained"),
      unusable("scan_at_1e7_m", [] { return ascii_xyz(random_points(2000, {1e7f, 0, 0})); },
               "scan has 0 points after range filter"),
      // loam takes rings from the elevation, as its original does, unless loam.fixed asks for the ring field;
      // legoloam's range image leaves out points whose ring is not one of its rows
      with_params(unusable("ring_out_of_range_loam", rings_out_of_range, "not converged"),
                  [](OdometryParams& p) { p.method = "loam"; }),
      with_params(unusable("ring_out_of_range_loam_fixed", rings_out_of_range,
                           "ring field value 65535 out of range (at most 1023)"),
                  [](OdometryParams& p) {
                    p.method = "loam";
                    p.loam.fixed = true;
                  }),
      with_params(unusable("ring_out_of_range_legoloam", rings_out_of_range, "no features"),
                  [](OdometryParams& p) { p.method = "legoloam"; }),
  };
}

std::vector<Row> trajectory_rows() {
  const Input k = Input::kKitti, t = Input::kTum;
  return {
      error("kitti_11_columns", k, "k.txt", [] { return "1 0 0 0 0 1 0 0 0 0 1\n"; },
            "line 1: expected 12 numbers (the row-major top 3x4 of a pose), found 11"),
      error("kitti_13_columns", k, "k.txt", [] { return kitti_line(0, 0) + "1 0 0 0 0 1 0 0 0 0 1 0 7\n"; },
            "line 2: expected 12 numbers"),
      error("kitti_nan", k, "k.txt", [] { return "1 0 0 nan 0 1 0 0 0 0 1 0\n"; }, "line 1: non-finite value 'nan'"),
      error("kitti_not_a_number", k, "k.txt", [] { return "1 0 0 x 0 1 0 0 0 0 1 0\n"; }, "line 1: 'x' is not a number"),
      error("kitti_empty", k, "k.txt", [] { return "# nothing\n"; }, "no poses in the file"),
      error("kitti_rotation_all_zero", k, "k.txt", [] { return kitti_line(0, 0) + "0 0 0 1 0 0 0 2 0 0 0 3\n"; },
            "line 2: the 3x3 part is not a rotation"),
      error("kitti_rotation_off_by_0_1", k, "k.txt", [] { return kitti_line(0.1, 0); },
            "line 1: the 3x3 part is not a rotation"),
      with_check(cleaned("kitti_rotation_off_by_1e_4_replaced", k, "k.txt",
                         [] { return kitti_line(0, 0) + kitti_line(5e-5, 1) + kitti_line(0, 2); }, 3, 0, 0,
                         "1 rotations are orthonormal only to 1.0e-04"),
                 [](const PointCloud&, const Trajectory& tr) {
                   const Eigen::Matrix3d R = tr.poses[1].linear();
                   EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
                   EXPECT_EQ(tr.poses[1].translation().x(), 1.0);
                 }),
      with_check(cleaned("kitti_rotation_off_by_5e_7_kept", k, "k.txt", [] { return kitti_line(2.5e-7, 0); }, 1),
                 [](const PointCloud&, const Trajectory& tr) { EXPECT_EQ(tr.poses[0].linear()(0, 1), 2.5e-7); }),
      error("tum_7_columns", t, "t.txt", [] { return "0 1 2 3 0 0 0\n"; },
            "line 1: expected 8 numbers (stamp x y z qx qy qz qw), found 7"),
      error("tum_9_columns", t, "t.txt", [] { return "0" + kTumPose + "1 1 2 3 0 0 0 1 9\n"; }, "line 2: expected 8 numbers"),
      error("tum_nan_stamp", t, "t.txt", [] { return "nan" + kTumPose; }, "line 1: non-finite value 'nan'"),
      error("tum_inf_position", t, "t.txt", [] { return "0 1 inf 3 0 0 0 1\n"; }, "line 1: non-finite value 'inf'"),
      error("tum_zero_quaternion", t, "t.txt", [] { return "0 1 2 3 0 0 0 0\n"; }, "line 1: the quaternion has zero length"),
      with_check(cleaned("tum_quaternion_not_unit_normalised", t, "t.txt", [] { return "0 1 2 3 0 0 0 2\n"; }, 1),
                 [](const PointCloud&, const Trajectory& tr) {
                   EXPECT_TRUE(tr.poses[0].linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
                 }),
      error("tum_stamps_backwards", t, "t.txt", [] { return "1" + kTumPose + "2" + kTumPose + "1.5" + kTumPose; },
            "line 3: stamp 1.500000000 is before the previous pose's 2.000000000 (time runs backwards)"),
      cleaned("tum_equal_stamps_kept", t, "t.txt", [] { return "1" + kTumPose + "1" + kTumPose; }, 2),
  };
}

std::vector<Row> all_rows() {
  std::vector<Row> rows = scan_rows();
  for (Row& r : trajectory_rows()) rows.push_back(std::move(r));
  return rows;
}

// ---- running a row ----

class BadInput : public ::testing::TestWithParam<Row> {
 protected:
  // Reads the row's file as its input kind; stderr is captured into `warning`.
  void read(const std::filesystem::path& path, PointCloud& cloud, Trajectory& trajectory, ScanReadReport& report) {
    const Row& row = GetParam();
    ::testing::internal::CaptureStderr();
    try {
      if (row.input == Input::kScan) {
        cloud = read_scan(path, &report);
        read_scan_warn(path);
      } else {
        trajectory = read_trajectory(path, row.input == Input::kKitti ? TrajectoryFormat::kKitti : TrajectoryFormat::kTum);
      }
    } catch (...) {
      warning = ::testing::internal::GetCapturedStderr();
      throw;
    }
    warning = ::testing::internal::GetCapturedStderr();
  }

  std::string warning;
};

void expect_finite(const FrameResult& frame) {
  EXPECT_TRUE(frame.T_world_frame.matrix().allFinite()) << "frame " << frame.index << " has a non-finite pose";
}

// The scan twice, 0.1 s apart: the first frame has nothing to register to, the second registers to the first.
void expect_unusable(const Row& row, const PointCloud& scan) {
  cpu::CpuBackend backend(2);
  Odometry odometry(backend, row.params);
  try {
    expect_finite(odometry.add_frame(scan, 0.0));
    const FrameResult second = odometry.add_frame(scan, 0.1);
    expect_finite(second);
    EXPECT_NE(second.health.verdict, FrameVerdict::kOk) << "an unusable scan passed as ok";
    EXPECT_NE(second.health.reason.find(row.problem), std::string::npos) << "reason: " << second.health.reason;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(row.problem), std::string::npos) << "message: " << e.what();
  }
  for (const auto& pose : odometry.trajectory().poses) EXPECT_TRUE(pose.matrix().allFinite());
}

TEST_P(BadInput, HasItsStatedOutcome) {
  const Row& row = GetParam();
  const auto path = test::temp_dir("bad_input_" + row.name) / row.file;
  if (row.bytes) test::write_file(path, row.bytes());
  PointCloud cloud;
  Trajectory trajectory;
  ScanReadReport report;
  if (row.outcome == Outcome::kError) {
    const std::string message = test::input_error_of([&] { read(path, cloud, trajectory, report); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << "message does not name the file: " << message;
    EXPECT_NE(message.find(row.problem), std::string::npos) << "message: " << message << "\nmissing: " << row.problem;
    return;
  }
  ASSERT_NO_THROW(read(path, cloud, trajectory, report));
  EXPECT_EQ(report.dropped_nonfinite, row.nonfinite);
  EXPECT_EQ(report.dropped_zero, row.zero);
  if (row.outcome == Outcome::kUnusable) return expect_unusable(row, cloud);
  EXPECT_EQ(row.input == Input::kScan ? cloud.size() : trajectory.size(), row.kept);
  if (row.problem.empty()) {
    EXPECT_EQ(warning, "");
  } else {
    EXPECT_NE(warning.find(path.string() + ": " + row.problem), std::string::npos) << "stderr: " << warning;
  }
  if (row.check) row.check(cloud, trajectory);
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(all_rows()),
                         [](const ::testing::TestParamInfo<Row>& info) { return info.param.name; });

}  // namespace
}  // namespace canyon
