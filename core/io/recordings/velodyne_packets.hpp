#pragma once
// One Velodyne data packet (the 1206-byte UDP payload): 12 blocks of 0xFFEE flag, azimuth (hundredths of a
// degree) and 32 returns of distance (u16, the model's unit) and reflectivity (u8); then the timestamp
// (microseconds past the hour) and the factory bytes (return mode, product id). All little endian.
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/io/recordings/velodyne_models.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon::io_detail {

constexpr std::size_t kVelodynePacketBytes = 1206;
constexpr int kVelodyneBlocks = 12;
constexpr int kVelodyneChannels = 32;

// The return-mode factory byte.
constexpr uint8_t kReturnStrongest = 0x37;
constexpr uint8_t kReturnLast = 0x38;
constexpr uint8_t kReturnDual = 0x39;

struct VelodynePacket {
  std::array<uint16_t, kVelodyneBlocks> azimuth;
  std::array<std::array<uint16_t, kVelodyneChannels>, kVelodyneBlocks> distance;
  std::array<std::array<uint8_t, kVelodyneChannels>, kVelodyneBlocks> reflectivity;
  uint32_t timestamp_us;
  uint8_t return_mode, product_id;
};

// False (out untouched beyond what was read) when a block's flag is not 0xFFEE or an azimuth is 36000 or more.
bool parse_velodyne_packet(const uint8_t* bytes, VelodynePacket& out);

// Dual return packets repeat each azimuth in two blocks (last, then strongest or second strongest).
bool has_dual_layout(const VelodynePacket& packet);

// The packet's points for one model and return layout. Tables are built once, so decoding does no trigonometry.
class VelodyneDecoder {
 public:
  VelodyneDecoder(const VelodyneModel& model, bool dual);

  // Appends the returns of blocks [first_block, end_block) within range, in block then channel order: x forward,
  // y left, z up; the azimuth interpolated per firing towards the next firing sequence's; time in seconds
  // since time_origin (packet_time_s is the packet's timestamp there). A dual packet's second return is
  // dropped where it repeats the first.
  void decode(const VelodynePacket& packet, int first_block, int end_block, double packet_time_s,
              PointCloud& out) const;

 private:
  const VelodyneModel& model_;
  int step_;  // blocks per firing sequence: 2 in dual return mode
  int min_raw_ = 0, max_raw_ = 0;  // the kept distances, in the model's units
  std::array<float, kVelodyneChannels> cos_el_{}, sin_el_{};
  std::array<float, kVelodyneChannels> firing_fraction_{};  // of the block, for the azimuth interpolation
  std::array<float, kVelodyneChannels> offset_cdeg_{};      // azimuth offset, hundredths of a degree
  std::array<double, kVelodyneChannels> firing_s_{};
};

}  // namespace canyon::io_detail
