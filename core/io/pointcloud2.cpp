#include "core/io/detail/pointcloud2.hpp"

#include <cstring>

#include "core/io/detail/cloud_assembly.hpp"
#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/scratch.hpp"

namespace canyon::io_detail {
namespace {

// ROS 1 serialisation: little-endian, packed, strings and arrays prefixed by a uint32 length.
class Ros1Cursor {
 public:
  Ros1Cursor(std::string_view bytes, const std::string& where) : bytes_(bytes), where_(where) {}

  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    if constexpr (kHostBigEndian) v = byteswapped(v);
    at_ += sizeof(T);
    return v;
  }
  std::string_view bytes(const char* what) {
    const uint32_t n = get<uint32_t>(what);
    need(n, what);
    const std::string_view out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (bytes_.size() - at_ < n) {
      throw_file_error(where_, std::string("PointCloud2 message ends inside its ") + what + " (" +
                                   std::to_string(bytes_.size()) + " bytes)");
    }
  }
  std::string_view bytes_;
  const std::string& where_;
  std::size_t at_ = 0;
};

bool scalar_type_of(uint8_t datatype, ScalarType& type) {
  switch (datatype) {
    case kInt8: type = {ScalarKind::kSigned, 1}; return true;
    case kUint8: type = {ScalarKind::kUnsigned, 1}; return true;
    case kInt16: type = {ScalarKind::kSigned, 2}; return true;
    case kUint16: type = {ScalarKind::kUnsigned, 2}; return true;
    case kInt32: type = {ScalarKind::kSigned, 4}; return true;
    case kUint32: type = {ScalarKind::kUnsigned, 4}; return true;
    case kFloat32: type = {ScalarKind::kFloat, 4}; return true;
    case kFloat64: type = {ScalarKind::kFloat, 8}; return true;
    default: return false;
  }
}

void check_layout(const PointCloud2Msg& msg, const std::string& where, std::vector<FieldSpec>& specs) {
  for (const PointField2& f : msg.fields) {
    FieldSpec spec{f.name, {}, f.count};
    if (!scalar_type_of(f.datatype, spec.type)) {
      throw_file_error(where, "field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
    }
    if (uint64_t(f.offset) + uint64_t(spec.bytes()) > msg.point_step) {
      throw_file_error(where, "field '" + f.name + "' (offset " + std::to_string(f.offset) + ", " +
                                  std::to_string(spec.bytes()) + " bytes) runs past point_step " +
                                  std::to_string(msg.point_step));
    }
    specs.push_back(std::move(spec));
  }
  const uint64_t row_bytes = uint64_t(msg.width) * msg.point_step;
  if (msg.height > 0 && row_bytes > msg.row_step) {
    throw_file_error(where, "width " + std::to_string(msg.width) + " x point_step " + std::to_string(msg.point_step) +
                                " exceeds row_step " + std::to_string(msg.row_step));
  }
  if (uint64_t(msg.row_step) * msg.height != msg.data_size) {
    throw_file_error(where, "row_step " + std::to_string(msg.row_step) + " x height " + std::to_string(msg.height) +
                                " disagrees with the " + std::to_string(msg.data_size) + " bytes of data");
  }
}

}  // namespace

PointCloud2Msg parse_ros1_pointcloud2(std::string_view message, const std::string& where) {
  Ros1Cursor in(message, where);
  PointCloud2Msg msg;
  in.get<uint32_t>("header");  // seq
  msg.stamp_sec = in.get<uint32_t>("header");
  msg.stamp_nsec = in.get<uint32_t>("header");
  msg.frame_id = std::string(in.bytes("frame_id"));
  msg.height = in.get<uint32_t>("height");
  msg.width = in.get<uint32_t>("width");
  const uint32_t fields = in.get<uint32_t>("fields");
  if (fields > message.size()) throw_file_error(where, "PointCloud2 message claims " + std::to_string(fields) + " fields");
  for (uint32_t k = 0; k < fields; ++k) {
    PointField2 f;
    f.name = std::string(in.bytes("fields"));
    f.offset = in.get<uint32_t>("fields");
    f.datatype = in.get<uint8_t>("fields");
    f.count = in.get<uint32_t>("fields");
    msg.fields.push_back(std::move(f));
  }
  msg.is_bigendian = in.get<uint8_t>("is_bigendian") != 0;
  msg.point_step = in.get<uint32_t>("point_step");
  msg.row_step = in.get<uint32_t>("row_step");
  const std::string_view data = in.bytes("data");
  msg.data = reinterpret_cast<const uint8_t*>(data.data());
  msg.data_size = data.size();
  msg.is_dense = in.get<uint8_t>("is_dense") != 0;
  return msg;
}

std::string describe_fields(const PointCloud2Msg& msg) {
  static const char* kTypes[] = {"?", "I1", "U1", "I2", "U2", "I4", "U4", "F4", "F8"};
  std::string out;
  for (const PointField2& f : msg.fields) {
    out += (out.empty() ? "" : " ") + f.name + ":" + kTypes[f.datatype <= 8 ? f.datatype : 0] + "@" +
           std::to_string(f.offset) + (f.count != 1 ? "x" + std::to_string(f.count) : "");
  }
  return out;
}

PointCloud decode_pointcloud2(const PointCloud2Msg& msg, const std::string& where, ScanReadReport& report) {
  std::vector<FieldSpec> specs;
  check_layout(msg, where, specs);
  const std::size_t n = std::size_t(msg.width) * msg.height;
  // Organised clouds may pad their rows; the columns need one stride, so padded rows are packed first.
  const uint8_t* data = msg.data;
  ScratchLease lease(ScratchSlot::kFieldBytes);
  const std::size_t row_bytes = std::size_t(msg.width) * msg.point_step;
  if (msg.height > 1 && msg.row_step != row_bytes) {
    std::string& packed = lease.bytes();
    packed.resize(row_bytes * msg.height);
    for (uint32_t r = 0; r < msg.height; ++r) {
      std::memcpy(packed.data() + r * row_bytes, msg.data + std::size_t(r) * msg.row_step, row_bytes);
    }
    data = reinterpret_cast<const uint8_t*>(packed.data());
  }
  std::vector<ColumnView> columns;
  for (const PointField2& f : msg.fields) columns.push_back({data + f.offset, msg.point_step});
  PointCloud cloud = assemble_cloud(specs, columns, n, msg.is_bigendian, where, report);
  // Clock readings (absolute per-point times) become offsets from the message stamp, as relative ones are.
  if (report.has_absolute_time) {
    const float shift = static_cast<float>(report.absolute_time_origin - msg.stamp());
    for (float& t : cloud.time) t += shift;
    report.absolute_time_origin = msg.stamp();
  }
  return cloud;
}

}  // namespace canyon::io_detail
