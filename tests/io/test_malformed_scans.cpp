// Malformed scans, case by case: each is a generated file, and each must give an InputError naming the file and
// the problem. Unusable points are dropped and counted, not errors.
#include <gtest/gtest.h>
#include <lzf.h>

#include <cmath>
#include <limits>

#include "core/io/scan_io.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

class MalformedScan : public ::testing::Test {
 protected:
  // Writes the file and returns the message of the InputError read_scan throws on it.
  std::string error_for(const std::string& name, const std::string& bytes) {
    const auto path = dir_ / name;
    test::write_file(path, bytes);
    const std::string message = test::input_error_of([&] { read_scan(path); });
    EXPECT_NE(message.find(name), std::string::npos) << "message does not name the file: " << message;
    return message;
  }
  std::filesystem::path dir_ = test::temp_dir("io_malformed");
};

#define EXPECT_CONTAINS(text, fragment) \
  EXPECT_NE(std::string(text).find(fragment), std::string::npos) << "message: " << (text)

std::string pcd_header(const std::string& fields, const std::string& size, const std::string& type,
                       const std::string& count, const std::string& counts_and_data) {
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count + "\n" +
         counts_and_data;
}

std::string xyzi_header(std::size_t points, const std::string& data) {
  return pcd_header(
      "x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1",
      "WIDTH " + std::to_string(points) + "\nHEIGHT 1\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n");
}

std::string floats(std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) test::put(out, 1.0f + i);
  return out;
}

TEST_F(MalformedScan, TruncatedBinaryPcd) {
  const std::string m = error_for("short.pcd", xyzi_header(10, "binary") + floats(37));
  EXPECT_CONTAINS(m, "truncated: expected 160 bytes of point data, found 148");
}

TEST_F(MalformedScan, TruncatedAsciiPcd) {
  EXPECT_CONTAINS(error_for("short_ascii.pcd", xyzi_header(3, "ascii") + "1 2 3 4\n5 6 7 8\n"),
                  "truncated: expected 3 points, found 2");
}

TEST_F(MalformedScan, TruncatedCompressedPcd) {
  const std::string raw = floats(40);
  std::string stream(200, '\0');
  const unsigned c = lzf_compress(raw.data(), raw.size(), stream.data(), stream.size());
  std::string data;
  test::put(data, uint32_t(c));
  test::put(data, uint32_t(raw.size()));
  data += stream.substr(0, c / 2);
  EXPECT_CONTAINS(error_for("short_lzf.pcd", xyzi_header(10, "binary_compressed") + data), "truncated");
  EXPECT_CONTAINS(error_for("no_sizes.pcd", xyzi_header(10, "binary_compressed") + "abc"), "truncated");
}

TEST_F(MalformedScan, CorruptLzfStream) {
  std::string data;
  test::put(data, uint32_t(32));
  test::put(data, uint32_t(160));
  data += std::string(32, '\xff');  // a back-reference before the start of the output
  EXPECT_CONTAINS(error_for("corrupt.pcd", xyzi_header(10, "binary_compressed") + data), "corrupt LZF stream");

  // A size word claiming far more than any LZF stream of that length can hold is refused before allocating.
  std::string bomb;
  test::put(bomb, uint32_t(32));
  test::put(bomb, uint32_t(100'000'000 * 16u));
  bomb += std::string(32, '\0');
  EXPECT_CONTAINS(error_for("bomb.pcd", xyzi_header(100'000'000, "binary_compressed") + bomb),
                  "32 compressed bytes cannot hold 1600000000");
}

TEST_F(MalformedScan, BadPcdHeaders) {
  const std::string tail = "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n" + floats(4);
  EXPECT_CONTAINS(error_for("data.pcd", xyzi_header(1, "binary_zipped") + floats(4)),
                  "unknown DATA encoding 'binary_zipped'");
  EXPECT_CONTAINS(error_for("fields.pcd", "VERSION 0.7\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n" + tail),
                  "no FIELDS line");
  EXPECT_CONTAINS(error_for("size.pcd", pcd_header("x y z intensity", "4 4 4", "F F F F", "1 1 1 1", tail)),
                  "SIZE has 3 entries for 4 FIELDS");
  EXPECT_CONTAINS(error_for("type.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F F F", "1 1 1 1", tail)),
                  "TYPE has 5 entries for 4 FIELDS");
  EXPECT_CONTAINS(error_for("count.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1", tail)),
                  "COUNT has 2 entries for 4 FIELDS");
  EXPECT_CONTAINS(error_for("letter.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F X", "1 1 1 1", tail)),
                  "unknown TYPE 'X'");
  EXPECT_CONTAINS(error_for("half.pcd", pcd_header("x y z intensity", "4 4 4 2", "F F F F", "1 1 1 1", tail)),
                  "TYPE F with SIZE 2 is not supported");
  EXPECT_CONTAINS(error_for("nodata.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1",
                                                     "WIDTH 1\nHEIGHT 1\nPOINTS 1\n")),
                  "no DATA line");
  EXPECT_CONTAINS(error_for("points.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1",
                                                     "WIDTH 10\nHEIGHT 1\nPOINTS 12\nDATA binary\n")),
                  "WIDTH * HEIGHT is 10 but POINTS is 12");
  EXPECT_CONTAINS(error_for("nocount.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1",
                                                      "WIDTH 0\nHEIGHT 0\nDATA binary\n")),
                  "no point count");
  EXPECT_CONTAINS(error_for("width.pcd", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1",
                                                    "WIDTH ten\nHEIGHT 1\nDATA binary\n")),
                  "WIDTH must be one non-negative integer");
  EXPECT_CONTAINS(error_for("notpcd.pcd", "ply\nformat ascii 1.0\n"), "not a PCD file");
}

TEST_F(MalformedScan, FieldsThatDoNotMapAsNeeded) {
  const std::string tail = "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n" + floats(4);
  EXPECT_CONTAINS(error_for("noz.pcd", pcd_header("x y w intensity", "4 4 4 4", "F F F F", "1 1 1 1", tail)),
                  "no 'z' field (fields: x y w intensity)");
  EXPECT_CONTAINS(error_for("twice.pcd", pcd_header("x y z x", "4 4 4 4", "F F F F", "1 1 1 1", tail)),
                  "field 'x' appears twice");
  EXPECT_CONTAINS(error_for("vector.pcd", pcd_header("x y z", "4 4 4", "F F F", "1 1 2", tail)),
                  "field 'z' has 2 elements per point");
}

// The header promises one layout and the data holds another: doubles where it says floats, or the reverse.
TEST_F(MalformedScan, FieldSizesThatDoNotMatchTheData) {
  std::string doubles;
  for (int i = 0; i < 4 * 10; ++i) test::put(doubles, 1.0 + i);
  EXPECT_CONTAINS(error_for("too_long.pcd", xyzi_header(10, "binary") + doubles),
                  "expected 160 bytes of point data (10 points of 16 bytes), found 320: the field sizes do not "
                  "match the data");
  const std::string f8 =
      pcd_header("x y z intensity", "8 8 8 8", "F F F F", "1 1 1 1", "WIDTH 10\nHEIGHT 1\nPOINTS 10\nDATA binary\n");
  EXPECT_CONTAINS(error_for("too_short.pcd", f8 + floats(40)),
                  "truncated: expected 320 bytes of point data, found 160");

  const std::string raw = doubles;
  std::string stream(raw.size() * 2, '\0');
  const unsigned c = lzf_compress(raw.data(), raw.size(), stream.data(), stream.size());
  std::string data;
  test::put(data, uint32_t(c));
  test::put(data, uint32_t(raw.size()));
  data += stream.substr(0, c);
  EXPECT_CONTAINS(error_for("lzf_sizes.pcd", xyzi_header(10, "binary_compressed") + data),
                  "decompresses to 320 bytes, but the header's fields need 160");
}

TEST_F(MalformedScan, BadAsciiValues) {
  EXPECT_CONTAINS(error_for("values.pcd", xyzi_header(2, "ascii") + "1 2 3 4\n5 6 7\n"),
                  "line 11: expected 4 values, found 3");
  EXPECT_CONTAINS(error_for("word.pcd", xyzi_header(1, "ascii") + "1 2 abc 4\n"), "line 10: 'abc' is not a F4 value");
  EXPECT_CONTAINS(error_for("extra.pcd", xyzi_header(1, "ascii") + "1 2 3 4\n5 6 7 8\n"),
                  "line 11: more data lines than the 1 points");
  const std::string ring =
      pcd_header("x y z ring", "4 4 4 1", "F F F U", "1 1 1 1", "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n");
  EXPECT_CONTAINS(error_for("range.pcd", ring + "1 2 3 300\n"), "'300' is not a U1 value (field 'ring')");
  EXPECT_CONTAINS(error_for("sign.pcd", ring + "1 2 3 -1\n"), "'-1' is not a U1 value");
  EXPECT_CONTAINS(error_for("huge.pcd", xyzi_header(1000000, "ascii") + "1 2 3 4\n"), "truncated");
}

TEST_F(MalformedScan, BadPlyFiles) {
  const std::string vertex = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  EXPECT_CONTAINS(error_for("magic.ply", "plx\nformat ascii 1.0\n"), "not a PLY file");
  EXPECT_CONTAINS(error_for("format.ply", "ply\nformat binary_middle_endian 1.0\n" + vertex + "end_header\n"),
                  "line 2: unknown format 'binary_middle_endian'");
  EXPECT_CONTAINS(error_for("noend.ply", "ply\nformat ascii 1.0\n" + vertex), "no end_header");
  EXPECT_CONTAINS(error_for("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"),
                  "line 4: unknown property type 'float128'");
  EXPECT_CONTAINS(error_for("list.ply",
                            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                            "property float z\nproperty list uchar int n\nend_header\n1 2 3 1 0\n"),
                  "vertex property 'n' is a list");
  EXPECT_CONTAINS(error_for("novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"),
                  "no 'vertex' element");
  EXPECT_CONTAINS(
      error_for("short.ply", "ply\nformat binary_little_endian 1.0\n" + vertex + "end_header\n" + floats(5)),
      "truncated: expected 24 bytes of point data, found 20");
  EXPECT_CONTAINS(
      error_for("long.ply", "ply\nformat binary_little_endian 1.0\n" + vertex + "end_header\n" + floats(12)),
      "the property types do not match the data");
  EXPECT_CONTAINS(error_for("ascii.ply", "ply\nformat ascii 1.0\n" + vertex + "end_header\n1 2 3\n"),
                  "truncated: expected 2 points, found 1");
  EXPECT_CONTAINS(error_for("keyword.ply", "ply\nformat ascii 1.0\nvertices 3\nend_header\n"),
                  "line 3: unknown header keyword 'vertices'");
}

TEST_F(MalformedScan, KittiBinOfWrongLength) {
  EXPECT_CONTAINS(error_for("000000.bin", floats(4 * 3 + 1)), "size 52 bytes is not a multiple of 16");
}

TEST_F(MalformedScan, EmptyFilesOfEveryFormat) {
  for (const char* name : {"empty.pcd", "empty.ply", "empty.bin"}) EXPECT_CONTAINS(error_for(name, ""), "empty file");
}

TEST_F(MalformedScan, MissingFileDirectoryAndUnknownExtension) {
  EXPECT_INPUT_ERROR([&] { read_scan(dir_ / "absent.pcd"); }, "absent.pcd", "no such file");
  std::filesystem::create_directories(dir_ / "folder.pcd");
  EXPECT_INPUT_ERROR([&] { read_scan(dir_ / "folder.pcd"); }, "folder.pcd", "is a directory");
  test::write_file(dir_ / "cloud.xyz", "1 2 3\n");
  EXPECT_INPUT_ERROR([&] { read_scan(dir_ / "cloud.xyz"); }, "cloud.xyz", "unknown scan extension '.xyz'");
}

// Drivers emit NaN or (0, 0, 0) for beams without a return: they are dropped, counted, and reported once.
TEST_F(MalformedScan, UnusablePointsAreDroppedCountedAndWarned) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float xyz[][3] = {{1, 2, 3}, {nan, 0, 0}, {0, inf, 0}, {0, 0, -inf},
                          {0, 0, 0}, {0, 0, 0},   {4, 5, 6},   {0, 0, 1e-30f}};
  std::string data;
  for (int i = 0; i < 8; ++i) {
    for (float v : xyz[i]) test::put(data, v);
    test::put(data, float(i));
  }
  const auto path = dir_ / "holes.pcd";
  test::write_file(path, xyzi_header(8, "binary") + data);
  ScanReadReport report;
  const PointCloud c = read_scan(path, &report);
  EXPECT_EQ(report.points_in_file, 8u);
  EXPECT_EQ(report.dropped_nonfinite, 3u);
  EXPECT_EQ(report.dropped_zero, 2u);
  EXPECT_EQ(c.intensity, (std::vector<float>{0, 6, 7}));  // attributes follow their points

  ::testing::internal::CaptureStderr();
  EXPECT_EQ(read_scan_warn(path).size(), 3u);
  const std::string warning = ::testing::internal::GetCapturedStderr();
  EXPECT_CONTAINS(warning, "holes.pcd: dropped 5 of 8 points (3 NaN/Inf, 2 at (0,0,0))");
  EXPECT_EQ(std::count(warning.begin(), warning.end(), '\n'), 1);

  ::testing::internal::CaptureStderr();
  write_scan(dir_ / "clean.pcd", test::make_cloud(10));
  read_scan_warn(dir_ / "clean.pcd");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace canyon
