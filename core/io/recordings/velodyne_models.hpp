#pragma once
// The Velodyne sensors a pcap may hold, as their user manuals describe them: the elevation, azimuth offset and
// firing time of each of the 32 channel slots of a data block, the block's duration and the distance unit.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace canyon::io_detail {

enum class VelodyneModelId { kHdl32e, kVlp16, kVlp32c };

struct VelodyneModel {
  VelodyneModelId id;
  std::string_view name;    // "HDL-32E", as summaries print it
  std::string_view option;  // "hdl32e", as RecordingOptions::velodyne_model spells it
  uint8_t product_id;       // the factory byte this model sends
  // A data block's duration: one firing sequence (HDL-32E, VLP-32C) or two (VLP-16, 16 lasers twice).
  double block_us;
  double distance_resolution_m;
  double max_range_m;                      // the data sheet's
  std::array<double, 32> elevation_deg;    // by channel slot in a block
  std::array<double, 32> azimuth_offset_deg;  // added to the block azimuth (VLP-32C; 0 elsewhere)
  std::array<double, 32> firing_us;        // since the block's first firing
  std::array<uint16_t, 32> ring;           // elevation rank, 0 = lowest
};

// The shortest range kept, for every model: closer returns are the sensor's own housing and noise.
constexpr double kVelodyneMinRangeM = 0.4;

const VelodyneModel& velodyne_model(VelodyneModelId id);
// nullptr when unknown.
const VelodyneModel* velodyne_model_by_option(std::string_view option);
const VelodyneModel* velodyne_model_by_product(uint8_t product_id);
// "HDL-32E" for the three above, else "unknown" with the byte in hex: "0x21 (HDL-32E)".
std::string describe_product_id(uint8_t product_id);

}  // namespace canyon::io_detail
