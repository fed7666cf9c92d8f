// sensor_msgs/msg/PointCloud2 as ROS 2 encodes it: plain CDR (XCDR1), little- or big-endian as the
// encapsulation header says. Members are aligned to their size, counted from the byte after that header.
#include <cstring>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/pointcloud2.hpp"
#include "core/io/detail/scalar_field.hpp"
#include "core/io/recordings/ros2_bag.hpp"

namespace canyon::io_detail {
namespace {

constexpr std::size_t kEncapsulationBytes = 4;

class CdrReader {
 public:
  CdrReader(std::string_view message, const std::string& where) : msg_(message), where_(where) {
    need(kEncapsulationBytes, "the CDR encapsulation header");
    const auto kind = static_cast<unsigned>(static_cast<uint8_t>(msg_[1]));
    if (msg_[0] != 0 || kind > 1) {
      fail("encapsulation " + hex(0) + " " + hex(1) + " is not plain CDR (00 00 big-endian, 00 01 little-endian)");
    }
    swap_ = (kind == 0) != kHostBigEndian;
    pos_ = kEncapsulationBytes;
  }

  template <typename T>
  T number(const char* what) {
    align(sizeof(T));
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, msg_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return swap_ ? byteswapped(v) : v;
  }

  bool boolean(const char* what) { return number<uint8_t>(what) != 0; }

  // A CDR string: u32 length counting the terminating NUL, the characters, the NUL.
  std::string string(const char* what) {
    const uint32_t n = number<uint32_t>(what);
    need(n, what);
    std::string s(msg_.data() + pos_, n);
    pos_ += n;
    if (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }

  // A sequence's u32 element count, checked against the bytes left at `min_element_bytes` each.
  uint32_t count(std::size_t min_element_bytes, const char* what) {
    const uint32_t n = number<uint32_t>(what);
    if (static_cast<uint64_t>(n) * min_element_bytes > msg_.size() - pos_) {
      fail(std::string(what) + " says " + std::to_string(n) + " elements, more than the " +
           std::to_string(msg_.size() - pos_) + " bytes left hold");
    }
    return n;
  }

  const uint8_t* bytes(std::size_t n, const char* what) {
    need(n, what);
    const auto* p = reinterpret_cast<const uint8_t*>(msg_.data() + pos_);
    pos_ += n;
    return p;
  }

  [[noreturn]] void fail(const std::string& problem) const { throw_file_error(where_, problem); }

 private:
  void align(std::size_t n) {
    const std::size_t rel = pos_ - kEncapsulationBytes;
    pos_ += (n - rel % n) % n;
  }
  void need(std::size_t n, const char* what) const {
    if (pos_ > msg_.size() || n > msg_.size() - pos_) {
      fail(std::string("CDR message of ") + std::to_string(msg_.size()) + " bytes ends before " + what + " (byte " +
           std::to_string(pos_) + ", " + std::to_string(n) + " bytes)");
    }
  }
  std::string hex(std::size_t i) const {
    static const char* digits = "0123456789abcdef";
    const auto b = static_cast<uint8_t>(msg_[i]);
    return {digits[b >> 4], digits[b & 15]};
  }

  std::string_view msg_;
  const std::string& where_;
  std::size_t pos_ = 0;
  bool swap_ = false;
};

void read_stamp(CdrReader& cdr, uint32_t& sec, uint32_t& nsec) {
  const auto s = cdr.number<int32_t>("header.stamp.sec");
  if (s < 0) cdr.fail("header.stamp.sec is negative (" + std::to_string(s) + ")");
  sec = static_cast<uint32_t>(s);
  nsec = cdr.number<uint32_t>("header.stamp.nanosec");
}

}  // namespace

PointCloud2Msg parse_cdr_pointcloud2(std::string_view message, const std::string& where) {
  CdrReader cdr(message, where);
  PointCloud2Msg m;
  read_stamp(cdr, m.stamp_sec, m.stamp_nsec);
  m.frame_id = cdr.string("header.frame_id");
  m.height = cdr.number<uint32_t>("height");
  m.width = cdr.number<uint32_t>("width");
  // A PointField takes at least 13 bytes: an empty name (4), offset (4), datatype (1), count (4).
  const uint32_t n_fields = cdr.count(13, "the fields sequence");
  m.fields.resize(n_fields);
  for (PointField2& f : m.fields) {
    f.name = cdr.string("a field name");
    f.offset = cdr.number<uint32_t>("a field offset");
    f.datatype = cdr.number<uint8_t>("a field datatype");
    f.count = cdr.number<uint32_t>("a field count");
  }
  m.is_bigendian = cdr.boolean("is_bigendian");
  m.point_step = cdr.number<uint32_t>("point_step");
  m.row_step = cdr.number<uint32_t>("row_step");
  m.data_size = cdr.count(1, "the data sequence");
  m.data = cdr.bytes(m.data_size, "the point data");
  m.is_dense = cdr.boolean("is_dense");
  return m;
}

double cdr_header_stamp(std::string_view message, const std::string& where) {
  CdrReader cdr(message, where);
  PointCloud2Msg m;
  read_stamp(cdr, m.stamp_sec, m.stamp_nsec);
  return m.stamp();
}

}  // namespace canyon::io_detail
