#include "core/io/recordings/velodyne_packets.hpp"

#include <cmath>

namespace canyon::io_detail {
namespace {

constexpr int kCentidegrees = 36000;
constexpr std::size_t kBlockBytes = 100;  // flag 2, azimuth 2, 32 x (distance 2, reflectivity 1)

uint16_t u16(const uint8_t* p) { return uint16_t(p[0] | (p[1] << 8)); }

struct CosSin {
  float c, s;
};

// cos and sin at every hundredth of a degree, one spare entry so that interpolating below 360 deg needs no wrap.
const std::array<CosSin, kCentidegrees + 1>& rotation_table() {
  static const auto table = [] {
    std::array<CosSin, kCentidegrees + 1> t{};
    for (int i = 0; i <= kCentidegrees; ++i) {
      const double a = i * (M_PI / 18000.0);
      t[i] = {float(std::cos(a)), float(std::sin(a))};
    }
    return t;
  }();
  return table;
}

}  // namespace

bool parse_velodyne_packet(const uint8_t* bytes, VelodynePacket& out) {
  for (int b = 0; b < kVelodyneBlocks; ++b) {
    const uint8_t* block = bytes + b * kBlockBytes;
    if (block[0] != 0xFF || block[1] != 0xEE) return false;
    out.azimuth[b] = u16(block + 2);
    if (out.azimuth[b] >= kCentidegrees) return false;
    for (int c = 0; c < kVelodyneChannels; ++c) {
      out.distance[b][c] = u16(block + 4 + 3 * c);
      out.reflectivity[b][c] = block[6 + 3 * c];
    }
  }
  const uint8_t* tail = bytes + kVelodyneBlocks * kBlockBytes;
  out.timestamp_us = uint32_t(tail[0]) | (uint32_t(tail[1]) << 8) | (uint32_t(tail[2]) << 16) | (uint32_t(tail[3]) << 24);
  out.return_mode = tail[4];
  out.product_id = tail[5];
  return true;
}

bool has_dual_layout(const VelodynePacket& packet) {
  for (int b = 0; b < kVelodyneBlocks; b += 2) {
    if (packet.azimuth[b] != packet.azimuth[b + 1]) return false;
  }
  return true;
}

VelodyneDecoder::VelodyneDecoder(const VelodyneModel& model, bool dual) : model_(model), step_(dual ? 2 : 1) {
  for (int c = 0; c < kVelodyneChannels; ++c) {
    const double el = model.elevation_deg[c] * (M_PI / 180.0);
    cos_el_[c] = float(std::cos(el));
    sin_el_[c] = float(std::sin(el));
    firing_fraction_[c] = float(model.firing_us[c] / model.block_us);
    offset_cdeg_[c] = float(model.azimuth_offset_deg[c] * 100.0);
    firing_s_[c] = model.firing_us[c] * 1e-6;
  }
  // In distance units, rounded inwards only past a representation error: 0.4 m is 200 units of 2 mm.
  min_raw_ = int(std::ceil(kVelodyneMinRangeM / model.distance_resolution_m - 1e-6));
  max_raw_ = int(std::floor(model.max_range_m / model.distance_resolution_m + 1e-6));
}

void VelodyneDecoder::decode(const VelodynePacket& packet, int first_block, int end_block, double packet_time_s,
                             PointCloud& out) const {
  const auto& table = rotation_table();
  const float unit = float(model_.distance_resolution_m);
  for (int b = first_block; b < end_block; ++b) {
    const int azimuth = packet.azimuth[b];
    // The next firing sequence's azimuth bounds this one's sweep; the packet's last takes the previous sweep.
    const int diff = b + step_ < kVelodyneBlocks ? packet.azimuth[b + step_] - azimuth : azimuth - packet.azimuth[b - step_];
    const float sweep = float((diff + kCentidegrees) % kCentidegrees);
    const double block_time = packet_time_s + (b / step_) * model_.block_us * 1e-6;
    const bool second_return = step_ == 2 && (b % 2) == 1;
    const auto& distance = packet.distance[b];
    const auto& reflectivity = packet.reflectivity[b];
    for (int c = 0; c < kVelodyneChannels; ++c) {
      const int raw = distance[c];
      if (raw < min_raw_ || raw > max_raw_) continue;  // 0, no return, among them
      if (second_return && distance[c] == packet.distance[b - 1][c] && reflectivity[c] == packet.reflectivity[b - 1][c]) {
        continue;
      }
      float a = float(azimuth) + sweep * firing_fraction_[c] + offset_cdeg_[c];
      if (a < 0) a += kCentidegrees;
      if (a >= kCentidegrees) a -= kCentidegrees;
      const int i = int(a);
      const float f = a - float(i);
      const float cos_az = table[i].c + f * (table[i + 1].c - table[i].c);
      const float sin_az = table[i].s + f * (table[i + 1].s - table[i].s);
      const float d = float(raw) * unit;
      const float horizontal = d * cos_el_[c];
      out.points.push_back({horizontal * cos_az, -horizontal * sin_az, d * sin_el_[c]});
      out.intensity.push_back(float(reflectivity[c]));
      out.ring.push_back(model_.ring[c]);
      out.time.push_back(float(block_time + firing_s_[c]));
    }
  }
}

}  // namespace canyon::io_detail
