// Velodyne packet captures: the real HDL-32E and VLP-16 captures in $CANYON_DATA against an independent decoder's
// frames, and captures written here byte by byte whose points follow from the data sheets' formulas.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>

#include "core/io/recording.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;
using test::put;

constexpr double kDeg = M_PI / 180.0;
const char* kHdl32 = "velodyne_ouster_pcaps/hdl32_example.pcap";
const char* kVlp16 = "velodyne_ouster_pcaps/velodyne_vlp16.pcap";

// The data sheets' vertical angles by firing slot (HDL-32E manual; VLP-32C manual table 9-2) and VLP-32C's
// azimuth offsets, typed here apart from the library's.
const double kHdl32Elevation[32] = {-30.67, -9.33, -29.33, -8.00, -28.00, -6.67, -26.67, -5.33, -25.33, -4.00, -24.00,
                                    -2.67,  -22.67, -1.33, -21.33, 0.00,  -20.00, 1.33,  -18.67, 2.67,  -17.33, 4.00,
                                    -16.00, 5.33,  -14.67, 6.67,  -13.33, 8.00,  -12.00, 9.33,  -10.67, 10.67};
const double kVlp32cElevation[32] = {-25,    -1,     -1.667, -15.639, -11.31, 0,      -0.667, -8.843,
                                     -7.254, 0.333,  -0.333, -6.148,  -5.333, 1.333,  0.667,  -4,
                                     -4.667, 1.667,  1,      -3.667,  -3.333, 3.333,  2.333,  -2.667,
                                     -3,     7,      4.667,  -2.333,  -2,     15,     10.333, -1.333};
const double kVlp32cAzimuthOffset[32] = {1.4, -4.2, 1.4, -1.4, 1.4, -1.4, 4.2, -1.4, 1.4, -4.2, 1.4,
                                         -1.4, 4.2, -1.4, 4.2, -1.4, 1.4, -4.2, 1.4, -4.2, 4.2, -1.4,
                                         1.4, -1.4, 1.4, -1.4, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4};

uint16_t rank(const double* elevation, int c) {
  uint16_t r = 0;
  for (int k = 0; k < 32; ++k) r += elevation[k] < elevation[c];
  return r;
}

fs::path data(const std::string& sub) { return test::data_dir() / sub; }

// ---- captures written byte by byte ----

struct Packet {
  std::array<uint16_t, 12> azimuth{};
  std::array<std::array<uint16_t, 32>, 12> distance{};
  std::array<std::array<uint8_t, 32>, 12> reflectivity{};
  uint32_t timestamp_us = 0;
  uint8_t return_mode = 0x37, product = 0x21;
  double host_s = 0;
};

std::string payload(const Packet& p) {
  std::string out;
  for (int b = 0; b < 12; ++b) {
    out += "\xFF\xEE";
    put(out, p.azimuth[b]);
    for (int c = 0; c < 32; ++c) {
      put(out, p.distance[b][c]);
      put(out, p.reflectivity[b][c]);
    }
  }
  put(out, p.timestamp_us);
  put(out, p.return_mode);
  put(out, p.product);
  return out;
}

// An IPv4/UDP datagram behind an Ethernet (link 1) or Linux cooked (link 113) header; network byte order.
std::string frame(const std::string& body, uint16_t port, int link) {
  std::string out;
  const auto be16 = [&](uint16_t v) { put(out, v, true); };
  if (link == 1) {
    out.append(12, '\x11');
    be16(0x0800);
  } else {
    be16(0);  // packet type: to us
    be16(1);  // ARPHRD_ETHER
    be16(6);
    out.append(8, '\x22');
    be16(0x0800);
  }
  out += '\x45';
  out += '\0';
  be16(uint16_t(28 + body.size()));
  out.append(4, '\0');  // id, flags, fragment offset
  out += '\x40';
  out += '\x11';  // UDP
  out.append(2, '\0');
  out += std::string("\xC0\xA8\x01\xC9\xFF\xFF\xFF\xFF", 8);
  be16(port);
  be16(port);
  be16(uint16_t(8 + body.size()));
  be16(0);
  return out + body;
}

struct Record {
  double host_s;
  std::string bytes;
};

std::string pcap_bytes(const std::vector<Record>& records, int link) {
  std::string out;
  put(out, uint32_t(0xA1B2C3D4));
  put(out, uint16_t(2));
  put(out, uint16_t(4));
  put(out, int32_t(0));
  put(out, uint32_t(0));
  put(out, uint32_t(65535));
  put(out, uint32_t(link));
  for (const Record& r : records) {
    const auto us = int64_t(std::llround(r.host_s * 1e6));
    put(out, uint32_t(us / 1000000));
    put(out, uint32_t(us % 1000000));
    put(out, uint32_t(r.bytes.size()));
    put(out, uint32_t(r.bytes.size()));
    out += r.bytes;
  }
  return out;
}

std::string pcapng_bytes(const std::vector<Record>& records) {
  std::string out;
  const auto block = [&](uint32_t type, const std::string& body) {
    std::string padded = body;
    padded.append((4 - padded.size() % 4) % 4, '\0');
    put(out, type);
    put(out, uint32_t(12 + padded.size()));
    out += padded;
    put(out, uint32_t(12 + padded.size()));
  };
  std::string shb;
  put(shb, uint32_t(0x1A2B3C4D));
  put(shb, uint16_t(1));
  put(shb, uint16_t(0));
  put(shb, int64_t(-1));
  block(0x0A0D0D0A, shb);
  std::string idb;
  put(idb, uint16_t(1));
  put(idb, uint16_t(0));
  put(idb, uint32_t(65535));
  block(1, idb);
  for (const Record& r : records) {
    const auto us = uint64_t(std::llround(r.host_s * 1e6));
    std::string epb;
    put(epb, uint32_t(0));
    put(epb, uint32_t(us >> 32));
    put(epb, uint32_t(us & 0xFFFFFFFFu));
    put(epb, uint32_t(r.bytes.size()));
    put(epb, uint32_t(r.bytes.size()));
    epb += r.bytes;
    block(6, epb);
  }
  return out;
}

std::vector<Record> records(const std::vector<Packet>& packets, int link, bool other_traffic) {
  std::vector<Record> out;
  for (const Packet& p : packets) {
    out.push_back({p.host_s, frame(payload(p), 2368, link)});
    if (other_traffic) out.push_back({p.host_s, frame(std::string(512, '\x07'), 8308, link)});  // position packets
  }
  return out;
}

fs::path write_capture(const std::string& name, const std::string& bytes) {
  const fs::path path = test::temp_dir("velodyne_pcap") / name;
  test::write_file(path, bytes);
  return path;
}

// HDL-32E, single return: 25 packets turning 3 deg a block from 300 deg, so the azimuth wraps at packets 1, 11
// and 21 (block 8); device time wraps past the hour after packet 18. Ranges vary by packet, block and channel;
// channel 3 has no return, 7 is nearer than 0.4 m, 11 farther than 100 m.
constexpr uint32_t kHdlStartUs = 3599990000u;
std::vector<Packet> hdl32_packets() {
  std::vector<Packet> packets(25);
  for (int k = 0; k < 25; ++k) {
    Packet& p = packets[k];
    p.timestamp_us = uint32_t((uint64_t(kHdlStartUs) + 553u * k) % 3600000000u);
    p.host_s = 1.7e9 + 553e-6 * k;
    for (int b = 0; b < 12; ++b) {
      p.azimuth[b] = uint16_t((30000 + 300 * (12 * k + b)) % 36000);
      for (int c = 0; c < 32; ++c) {
        p.distance[b][c] = uint16_t(c == 3 ? 0 : c == 7 ? 150 : c == 11 ? 60000 : 1000 + 97 * c + 13 * b + 7 * k);
        p.reflectivity[b][c] = uint8_t(7 * c + b + k);
      }
    }
  }
  return packets;
}

// What the data sheets make of block b, channel c of packet k: azimuth advanced by the sweep to the next firing
// sequence times the firing's share of the block.
struct Expected {
  Vec3f point;
  float time, intensity;
  uint16_t ring;
};

Expected expected_hdl32(const std::vector<Packet>& packets, int k, int b, int c, uint32_t t0_us) {
  const Packet& p = packets[k];
  const double azimuth = (p.azimuth[b] + 300.0 * (c * 1.152) / 46.08) / 100.0 * kDeg;
  const double d = p.distance[b][c] * 0.002, el = kHdl32Elevation[c] * kDeg;
  const double t_us = double((uint64_t(p.timestamp_us) + 3600000000u - t0_us) % 3600000000u) + 46.08 * b + 1.152 * c;
  return {{float(d * std::cos(el) * std::cos(azimuth)), float(-d * std::cos(el) * std::sin(azimuth)),
           float(d * std::sin(el))},
          float(t_us * 1e-6), float(p.reflectivity[b][c]), rank(kHdl32Elevation, c)};
}

void expect_near(const Expected& e, const PointCloud& cloud, std::size_t i, double tolerance_m) {
  ASSERT_LT(i, cloud.size());
  EXPECT_NEAR(cloud.points[i].x, e.point.x, tolerance_m) << "point " << i;
  EXPECT_NEAR(cloud.points[i].y, e.point.y, tolerance_m) << "point " << i;
  EXPECT_NEAR(cloud.points[i].z, e.point.z, tolerance_m) << "point " << i;
  EXPECT_NEAR(cloud.time[i], e.time, 1e-7) << "point " << i;
  EXPECT_EQ(cloud.intensity[i], e.intensity) << "point " << i;
  EXPECT_EQ(cloud.ring[i], e.ring) << "point " << i;
}

// Frame [(k0, b0), (k1, b1)) of the generated HDL-32E capture, channel by channel.
void expect_hdl32_frame(const std::vector<Packet>& packets, const PointCloud& cloud, int k0, int b0, int k1, int b1) {
  std::size_t i = 0;
  for (int k = k0; k <= k1; ++k) {
    for (int b = k == k0 ? b0 : 0; b < (k == k1 ? b1 : 12); ++b) {
      for (int c = 0; c < 32; ++c) {
        if (c == 3 || c == 7 || c == 11) continue;
        expect_near(expected_hdl32(packets, k, b, c, packets[k0].timestamp_us), cloud, i++, 1e-4);
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  EXPECT_EQ(i, cloud.size());
}

bool has_note(const RecordingSummary& s, const std::string& fragment) {
  for (const std::string& n : s.notes) {
    if (n.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(VelodynePcap, GeneratedHdl32PointsFollowTheFormulas) {
  const std::vector<Packet> packets = hdl32_packets();
  std::vector<Record> recs = records(packets, 1, true);
  Packet bad_flag = packets[5];
  std::string bad = payload(bad_flag);
  bad[100] = '\x00';  // block 1's flag
  recs.insert(recs.begin() + 4, {packets[1].host_s, frame(bad, 2368, 1)});
  recs.insert(recs.begin() + 4, {packets[1].host_s, frame(std::string(100, '\x01'), 2368, 1)});
  const fs::path path = write_capture("hdl.pcap", pcap_bytes(recs, 1));
  ASSERT_TRUE(is_recording(path));
  const auto rec = open_recording(path);
  ASSERT_EQ(rec->size(), 2u);
  EXPECT_EQ(rec->stamps()[0], packets[1].host_s);
  EXPECT_EQ(rec->stamps()[1], packets[11].host_s);
  EXPECT_EQ(rec->frame_name(1), path.string() + ", frame 1");
  expect_hdl32_frame(packets, rec->read(0), 1, 8, 11, 8);
  expect_hdl32_frame(packets, rec->read(1), 11, 8, 21, 8);  // across the hour
  const RecordingSummary s = rec->summary();
  EXPECT_EQ(s.format, "Velodyne pcap");
  ASSERT_EQ(s.topics.size(), 1u);
  EXPECT_EQ(s.topics[0].name, "velodyne");
  EXPECT_EQ(s.topics[0].type, "HDL-32E");
  EXPECT_EQ(s.topics[0].messages, 2u);
  EXPECT_EQ(s.topics[0].points_first, 120u * 29u);
  EXPECT_TRUE(has_note(s, "25 Velodyne data packets; skipped 25 other records")) << s.notes[2];
  EXPECT_TRUE(has_note(s, "and 2 malformed"));
  EXPECT_TRUE(has_note(s, "dropped the partial rotations before the first (20 blocks"));

  // The same packets behind Linux cooked headers, and in a pcapng file, give the same frames.
  for (const fs::path& other : {write_capture("sll.pcap", pcap_bytes(records(packets, 113, false), 113)),
                                write_capture("ng.pcap", pcapng_bytes(records(packets, 1, false)))}) {
    SCOPED_TRACE(other.string());
    const auto again = open_recording(other);
    ASSERT_EQ(again->size(), 2u);
    for (std::size_t f = 0; f < 2; ++f) test::expect_same_cloud(rec->read(f), again->read(f));
    EXPECT_EQ(again->stamps(), rec->stamps());
  }
}

TEST(VelodynePcap, CutAzimuthMovesTheFrameBoundary) {
  const std::vector<Packet> packets = hdl32_packets();
  const fs::path path = write_capture("hdl.pcap", pcap_bytes(records(packets, 1, false), 1));
  RecordingOptions options;
  options.cut_azimuth_deg = 180;
  const auto rec = open_recording(path, options);
  // The azimuth passes 180 deg at packets 6 and 16, block 8.
  ASSERT_EQ(rec->size(), 1u);
  EXPECT_EQ(rec->stamps()[0], packets[6].host_s);
  const PointCloud cloud = rec->read(0);
  expect_hdl32_frame(packets, cloud, 6, 8, 16, 8);
  const double first_azimuth = std::atan2(-cloud.points[0].y, cloud.points[0].x) / kDeg;
  EXPECT_NEAR(std::abs(first_azimuth), 180.0, 0.01);

  options.cut_azimuth_deg = 360;
  EXPECT_INPUT_ERROR([&] { open_recording(path, options); }, path.string(), "cut azimuth");
}

// VLP-32C in dual return mode: blocks in pairs (last, strongest) sharing an azimuth, 0.2 deg a pair from
// 359 deg, so the azimuth wraps at packet 0 block 10 and the 4 packets hold no complete rotation. The
// strongest return repeats the last in even channels (dropped) and differs in odd ones (kept).
TEST(VelodynePcap, GeneratedVlp32cDualReturnsKeepBothReturns) {
  std::vector<Packet> packets(4);
  for (int k = 0; k < 4; ++k) {
    Packet& p = packets[k];
    p.return_mode = 0x39;
    p.product = 0x28;
    p.timestamp_us = 1000000u + uint32_t(std::lround(331.776 * k));
    p.host_s = 1.6e9 + 331.776e-6 * k;
    for (int b = 0; b < 12; ++b) {
      p.azimuth[b] = uint16_t((35900 + 20 * (6 * k + b / 2)) % 36000);
      for (int c = 0; c < 32; ++c) {
        const uint16_t last = b % 2 == 0 ? uint16_t(2000 + 50 * c + 3 * b + k) : p.distance[b - 1][c];
        p.distance[b][c] = b % 2 == 1 && c % 2 == 1 ? uint16_t(last + 500) : last;
        p.reflectivity[b][c] = uint8_t(c + b / 2);
      }
    }
  }
  const fs::path path = write_capture("vlp32c.pcap", pcap_bytes(records(packets, 1, false), 1));
  const auto rec = open_recording(path);
  const RecordingSummary s = rec->summary();
  EXPECT_EQ(s.topics[0].type, "VLP-32C");
  EXPECT_TRUE(has_note(s, "return mode: dual"));
  EXPECT_TRUE(has_note(s, "no complete rotation"));
  ASSERT_EQ(rec->size(), 2u);
  EXPECT_EQ(rec->stamps()[1], packets[0].host_s);
  const PointCloud first = rec->read(0), second = rec->read(1);
  EXPECT_EQ(first.size(), 10u * 32u - 5u * 16u);  // blocks 0..9: 5 pairs, 48 points each
  std::size_t i = 0;
  for (int k = 0; k < 4; ++k) {
    for (int b = k == 0 ? 10 : 0; b < 12; ++b) {
      for (int c = 0; c < 32; ++c) {
        if (b % 2 == 1 && c % 2 == 0) continue;
        const Packet& p = packets[k];
        const double azimuth = (p.azimuth[b] + 20.0 * (2.304 * (c / 2)) / 55.296) / 100.0 + kVlp32cAzimuthOffset[c];
        const double d = p.distance[b][c] * 0.004, el = kVlp32cElevation[c] * kDeg;
        const double t_us = double(p.timestamp_us - packets[0].timestamp_us) + 55.296 * (b / 2) + 2.304 * (c / 2);
        const Expected e{{float(d * std::cos(el) * std::cos(azimuth * kDeg)),
                          float(-d * std::cos(el) * std::sin(azimuth * kDeg)), float(d * std::sin(el))},
                         float(t_us * 1e-6), float(p.reflectivity[b][c]), rank(kVlp32cElevation, c)};
        expect_near(e, second, i++, 1e-4);
        if (HasFailure()) return;
      }
    }
  }
  EXPECT_EQ(i, second.size());

  RecordingOptions options;
  options.velodyne_model = "VLP-16";
  const auto forced = open_recording(path, options);
  EXPECT_EQ(forced->summary().topics[0].type, "VLP-16");
  EXPECT_TRUE(has_note(forced->summary(), "as asked; the data (")) << forced->summary().notes[0];
  options.velodyne_model = "hdl64";
  EXPECT_INPUT_ERROR([&] { open_recording(path, options); }, path.string(), "unknown Velodyne model hdl64");
}

TEST(VelodynePcap, NotACaptureOrNoVelodyneDataIsAnInputError) {
  const fs::path garbage = write_capture("garbage.pcap", "this is not a packet capture, just some text");
  EXPECT_INPUT_ERROR([&] { open_recording(garbage); }, garbage.string(), "not a packet capture");
  EXPECT_INPUT_ERROR([&] { inspect_recording(garbage); }, garbage.string(), "not a packet capture");
  const fs::path none =
      write_capture("none.pcap", pcap_bytes({{1.0, frame(std::string(512, 'x'), 8308, 1)}, {2.0, "short"}}, 1));
  EXPECT_INPUT_ERROR([&] { open_recording(none); }, none.string(), "no Velodyne data packets", "2 records");
}

// ---- the real captures ----

// The reference decoder's points (velodyne_reference/PROVENANCE.md): 28-byte little-endian records.
struct RefPoint {
  float x, y, z, intensity;
  uint32_t time_ns;
  uint16_t azimuth_cdeg, ring, packet;
  uint8_t block, channel;
};

std::vector<RefPoint> read_reference(const fs::path& path) {
  const std::string bytes = test::read_file(path);
  std::vector<RefPoint> out(bytes.size() / 28);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char* r = bytes.data() + 28 * i;
    std::memcpy(&out[i].x, r, 16);
    std::memcpy(&out[i].time_ns, r + 16, 4);
    std::memcpy(&out[i].azimuth_cdeg, r + 20, 2);
    std::memcpy(&out[i].ring, r + 22, 2);
    std::memcpy(&out[i].packet, r + 24, 2);
    out[i].block = uint8_t(r[26]);
    out[i].channel = uint8_t(r[27]);
  }
  return out;
}

// Every data packet's block azimuths, read straight from the capture (Ethernet, IPv4, no options).
std::vector<std::array<uint16_t, 12>> block_azimuths(const fs::path& path) {
  const std::string f = test::read_file(path);
  std::vector<std::array<uint16_t, 12>> out;
  for (std::size_t at = 24; at + 16 <= f.size();) {
    uint32_t caplen = 0;
    std::memcpy(&caplen, f.data() + at + 8, 4);
    const auto* d = reinterpret_cast<const uint8_t*>(f.data() + at + 16);
    if (caplen == 42 + 1206 && d[36] == 0x09 && d[37] == 0x40) {  // UDP port 2368
      std::array<uint16_t, 12> a{};
      for (int b = 0; b < 12; ++b) a[b] = uint16_t(d[42 + 100 * b + 2] | (d[42 + 100 * b + 3] << 8));
      out.push_back(a);
    }
    at += 16 + caplen;
  }
  return out;
}

// Our frame against the reference's: the same points per ring in the same order; positions within 1 cm once
// the reference's block azimuth is advanced by the firing's share of the sweep to the next block (which the
// reference leaves out); times differing by the documented firing-time slip, within 0.5 us. Returns the largest
// position difference.
double compare_to_reference(const PointCloud& ours, const std::vector<RefPoint>& ref,
                            const std::vector<std::array<uint16_t, 12>>& azimuths, double block_us,
                            const std::function<double(int)>& firing_us,
                            const std::function<double(int)>& reference_slip_us) {
  std::map<uint16_t, std::vector<std::size_t>> ours_by_ring, ref_by_ring;
  for (std::size_t i = 0; i < ours.size(); ++i) ours_by_ring[ours.ring[i]].push_back(i);
  for (std::size_t j = 0; j < ref.size(); ++j) ref_by_ring[ref[j].ring].push_back(j);
  EXPECT_EQ(ours.size(), ref.size());
  EXPECT_EQ(ours_by_ring.size(), ref_by_ring.size());
  double worst = 0;
  for (const auto& [ring, refs] : ref_by_ring) {
    const std::vector<std::size_t>& mine = ours_by_ring[ring];
    EXPECT_EQ(mine.size(), refs.size()) << "ring " << ring;
    for (std::size_t n = 0; n < std::min(mine.size(), refs.size()); ++n) {
      const RefPoint& r = ref[refs[n]];
      const auto& a = azimuths.at(r.packet);
      const int sweep = r.block < 11 ? a[r.block + 1] - a[r.block] : a[r.block] - a[r.block - 1];
      const double delta = ((sweep + 36000) % 36000) / 100.0 * firing_us(r.channel) / block_us * kDeg;
      const double u = r.x, v = -r.y;  // (cos az, sin az) scaled
      const double x = u * std::cos(delta) - v * std::sin(delta), y = -(u * std::sin(delta) + v * std::cos(delta));
      const std::size_t i = mine[n];
      const double err = std::hypot(ours.points[i].x - x, ours.points[i].y - y, ours.points[i].z - r.z);
      worst = std::max(worst, err);
      EXPECT_LT(err, 0.01) << "ring " << ring << " packet " << r.packet << " block " << int(r.block);
      EXPECT_EQ(ours.intensity[i], r.intensity);
      EXPECT_NEAR(ours.time[i] * 1e6, r.time_ns * 1e-3 + reference_slip_us(r.channel), 0.5) << "ring " << ring;
      if (::testing::Test::HasFailure()) return worst;
    }
  }
  return worst;
}

void expect_elevations(const PointCloud& cloud, const std::vector<double>& by_ring) {
  std::vector<std::size_t> count(by_ring.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3f& p = cloud.points[i];
    ASSERT_LT(cloud.ring[i], by_ring.size());
    const double el = std::atan2(p.z, std::hypot(p.x, p.y)) / kDeg;
    ASSERT_NEAR(el, by_ring[cloud.ring[i]], 0.01) << "point " << i << " ring " << cloud.ring[i];
    ++count[cloud.ring[i]];
  }
  for (std::size_t r = 0; r < count.size(); ++r) EXPECT_GT(count[r], 0u) << "ring " << r;
}

TEST(VelodynePcapReal, Hdl32ExampleHoldsFiveRotationsAsTheReferenceDecodesThem) {
  CANYON_REQUIRE_DATA(kHdl32);
  CANYON_REQUIRE_DATA("velodyne_reference/hdl32_example/frame_01.bin");
  const auto rec = open_recording(data(kHdl32));
  ASSERT_EQ(rec->size(), 5u);
  EXPECT_TRUE(rec->warnings().empty());
  const RecordingSummary s = rec->summary();
  EXPECT_EQ(s.topics[0].type, "HDL-32E");
  EXPECT_EQ(s.topics[0].points_first, 43908u);  // the reference's frame 0
  EXPECT_NEAR(s.topics[0].first_stamp, 1355263365.412410, 1e-6);
  EXPECT_TRUE(has_note(s, "rotation rate 11.7"));
  const double period = (rec->stamps()[4] - rec->stamps()[0]) / 4;
  EXPECT_NEAR(1 / period, 11.7, 0.1);
  std::vector<double> elevation_by_ring(std::begin(kHdl32Elevation), std::end(kHdl32Elevation));
  std::sort(elevation_by_ring.begin(), elevation_by_ring.end());
  for (std::size_t f = 0; f < rec->size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const PointCloud cloud = rec->read(f);
    EXPECT_GT(cloud.size(), 43000u);
    EXPECT_LT(cloud.size(), 45500u);
    expect_elevations(cloud, elevation_by_ring);
    const auto [lo, hi] = std::minmax_element(cloud.time.begin(), cloud.time.end());
    EXPECT_GE(*lo, 0.0f);
    EXPECT_NEAR(*hi - *lo, 0.0853, 0.001);  // one rotation
  }
  const auto azimuths = block_azimuths(data(kHdl32));
  for (int f = 0; f < 2; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const auto ref = read_reference(data("velodyne_reference/hdl32_example/frame_0" + std::to_string(f) + ".bin"));
    // The reference fires channel c at c * 0.576 us, the manual at c * 1.152 us.
    const double worst = compare_to_reference(rec->read(std::size_t(f)), ref, azimuths, 46.08,
                                              [](int c) { return 1.152 * c; }, [](int c) { return 0.576 * c; });
    std::printf("HDL-32E frame %d: largest position difference from the reference %.2f mm\n", f, 1000 * worst);
  }
}

TEST(VelodynePcapReal, Vlp16CaptureIsDetectedDespiteItsFactoryByte) {
  CANYON_REQUIRE_DATA(kVlp16);
  CANYON_REQUIRE_DATA("velodyne_reference/velodyne_vlp16/frame_01.bin");
  const auto rec = open_recording(data(kVlp16));
  const RecordingSummary s = rec->summary();
  EXPECT_EQ(s.topics[0].type, "VLP-16");
  EXPECT_TRUE(has_note(s, "product 0x21 (HDL-32E); decoded as VLP-16, detected from the data")) << s.notes[0];
  EXPECT_TRUE(has_note(s, "no complete rotation"));
  ASSERT_EQ(rec->size(), 2u);  // both partial segments
  std::vector<double> elevation_by_ring;
  for (int r = 0; r < 16; ++r) elevation_by_ring.push_back(-15.0 + 2 * r);
  const auto azimuths = block_azimuths(data(kVlp16));
  for (int f = 0; f < 2; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const PointCloud cloud = rec->read(std::size_t(f));
    expect_elevations(cloud, elevation_by_ring);
    const auto ref = read_reference(data("velodyne_reference/velodyne_vlp16/frame_0" + std::to_string(f) + ".bin"));
    // The reference's firing times use float division: 3.456 us per firing of a sequence later than the manual's.
    const double worst = compare_to_reference(
        cloud, ref, azimuths, 110.592, [](int c) { return 55.296 * (c / 16) + 2.304 * (c % 16); },
        [](int c) { return -3.456 * (c % 16); });
    std::printf("VLP-16 frame %d: largest position difference from the reference %.2f mm\n", f, 1000 * worst);
  }
}

TEST(VelodynePcapReal, Vlp32NamedCaptureIsHdl32Data) {
  CANYON_REQUIRE_DATA("velodyne_ouster_pcaps/velodyne_vlp32.pcap");
  const RecordingSummary s = inspect_recording(data("velodyne_ouster_pcaps/velodyne_vlp32.pcap"));
  EXPECT_EQ(s.topics[0].type, "HDL-32E");
  const auto rec = open_recording(data("velodyne_ouster_pcaps/velodyne_vlp32.pcap"));
  std::vector<double> elevation_by_ring(std::begin(kHdl32Elevation), std::end(kHdl32Elevation));
  std::sort(elevation_by_ring.begin(), elevation_by_ring.end());
  expect_elevations(rec->read(0), elevation_by_ring);
}

TEST(VelodynePcapReal, TruncatedCaptureKeepsTheFramesBeforeTheCut) {
  CANYON_REQUIRE_DATA(kHdl32);
  const std::string bytes = test::read_file(data(kHdl32));
  // The record holding byte 70% of the file, cut 100 bytes into it.
  std::size_t record = 24;
  for (;;) {
    uint32_t caplen = 0;
    std::memcpy(&caplen, bytes.data() + record + 8, 4);
    if (record + 16 + caplen > bytes.size() * 7 / 10) break;
    record += 16 + caplen;
  }
  const fs::path path = write_capture("cut.pcap", bytes.substr(0, record + 100));
  const auto full = open_recording(data(kHdl32));
  const auto cut = open_recording(path);
  ASSERT_EQ(cut->size(), 3u);  // rotations start at data packets 62, 216, 370, 524; the cut falls near 600
  for (std::size_t f = 0; f < cut->size(); ++f) test::expect_same_cloud(full->read(f), cut->read(f));
  ASSERT_EQ(cut->warnings().size(), 1u);
  EXPECT_NE(cut->warnings()[0].find("the record at byte " + std::to_string(record) + " is cut off"), std::string::npos)
      << cut->warnings()[0];
  EXPECT_NE(cut->warnings()[0].find(path.string()), std::string::npos);
  EXPECT_TRUE(has_note(cut->summary(), "byte " + std::to_string(record)));
}

}  // namespace
}  // namespace canyon
