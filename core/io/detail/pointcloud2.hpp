#pragma once
// sensor_msgs/PointCloud2, as ROS 1 serialises it and as ROS 2 CDR encodes it, and its decoding into a
// PointCloud. Parsing only points into the message bytes; decode copies what canyon keeps.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/scan_io.hpp"

namespace canyon::io_detail {

// sensor_msgs/PointField datatypes.
enum PointFieldType : uint8_t { kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5, kUint32 = 6, kFloat32 = 7, kFloat64 = 8 };

struct PointField2 {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;
  uint32_t count = 1;
};

struct PointCloud2Msg {
  uint32_t stamp_sec = 0, stamp_nsec = 0;  // header.stamp
  std::string frame_id;
  uint32_t height = 0, width = 0;
  std::vector<PointField2> fields;
  bool is_bigendian = false;
  uint32_t point_step = 0, row_step = 0;
  const uint8_t* data = nullptr;  // into the message buffer, which must outlive this
  std::size_t data_size = 0;
  bool is_dense = false;

  double stamp() const { return static_cast<double>(stamp_sec) + static_cast<double>(stamp_nsec) * 1e-9; }
};

// `where` names the message in errors ("FILE, topic T, message i"). Both throw InputError when the message is
// shorter than its own lengths say.
PointCloud2Msg parse_ros1_pointcloud2(std::string_view message, const std::string& where);
PointCloud2Msg parse_cdr_pointcloud2(std::string_view message, const std::string& where);

// "x:F4@0 y:F4@4 ... ring:U2@16 time:F4@18": the layout as `canyon inspect` prints it.
std::string describe_fields(const PointCloud2Msg& msg);

// Every point of the cloud (Recording::read drops the unusable ones). Per-point times under any of the
// drivers' names become seconds from the message stamp: relative times stay as they are (float seconds,
// integer nanoseconds), absolute ones (clock readings) have the stamp subtracted. Throws InputError naming
// `where` when x/y/z are missing, a field runs past point_step, a datatype is unknown, or row_step, width,
// height and the data length disagree.
PointCloud decode_pointcloud2(const PointCloud2Msg& msg, const std::string& where, ScanReadReport& report);

}  // namespace canyon::io_detail
