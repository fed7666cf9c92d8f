#include "core/io/recordings/velodyne_models.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace canyon::io_detail {
namespace {

using Table = std::array<double, 32>;

// Ring = rank of the slot's elevation among the model's lasers; VLP-16's slots 16..31 repeat lasers 0..15.
std::array<uint16_t, 32> rank_elevations(const Table& elevation, int lasers) {
  std::array<int, 32> order{};
  std::iota(order.begin(), order.begin() + lasers, 0);
  std::stable_sort(order.begin(), order.begin() + lasers, [&](int a, int b) { return elevation[a] < elevation[b]; });
  std::array<uint16_t, 32> ring{};
  for (int r = 0; r < lasers; ++r) ring[order[r]] = uint16_t(r);
  for (int slot = lasers; slot < 32; ++slot) ring[slot] = ring[slot % lasers];
  return ring;
}

// HDL-32E User's Manual: vertical angles by firing order; lasers fire one after another every 1.152 us, 32 of them
// in a 46.08 us sequence (Appendix E: Dsr * 1.152). 2 mm distance unit, up to 100 m.
VelodyneModel make_hdl32e() {
  VelodyneModel m{VelodyneModelId::kHdl32e, "HDL-32E", "hdl32e", 0x21, 46.08, 0.002, 100.0, {}, {}, {}, {}};
  m.elevation_deg = {-30.67, -9.33, -29.33, -8.00, -28.00, -6.67, -26.67, -5.33, -25.33, -4.00, -24.00,
                     -2.67,  -22.67, -1.33, -21.33, 0.00,  -20.00, 1.33,  -18.67, 2.67,  -17.33, 4.00,
                     -16.00, 5.33,  -14.67, 6.67,  -13.33, 8.00,  -12.00, 9.33,  -10.67, 10.67};
  for (int s = 0; s < 32; ++s) m.firing_us[s] = 1.152 * s;
  m.ring = rank_elevations(m.elevation_deg, 32);
  return m;
}

// VLP-16 User Manual: laser IDs 0..15 at -15..15 deg interleaved; a block holds two firing sequences of 16 firings
// 2.304 us apart, each sequence 55.296 us. 2 mm distance unit, up to 100 m.
VelodyneModel make_vlp16() {
  VelodyneModel m{VelodyneModelId::kVlp16, "VLP-16", "vlp16", 0x22, 2 * 55.296, 0.002, 100.0, {}, {}, {}, {}};
  const double laser_deg[16] = {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};
  for (int s = 0; s < 32; ++s) {
    m.elevation_deg[s] = laser_deg[s % 16];
    m.firing_us[s] = 55.296 * (s / 16) + 2.304 * (s % 16);
  }
  m.ring = rank_elevations(m.elevation_deg, 16);
  return m;
}

// VLP-32C User Manual (Table 9-2, section 9.5): vertical angle and azimuth offset per laser ID; lasers fire in
// pairs every 2.304 us, a 55.296 us sequence per block. 4 mm distance unit, up to 200 m.
VelodyneModel make_vlp32c() {
  VelodyneModel m{VelodyneModelId::kVlp32c, "VLP-32C", "vlp32c", 0x28, 55.296, 0.004, 200.0, {}, {}, {}, {}};
  m.elevation_deg = {-25.000, -1.000,  -1.667, -15.639, -11.310, 0.000,  -0.667, -8.843,
                     -7.254,  0.333,   -0.333, -6.148,  -5.333,  1.333,  0.667,  -4.000,
                     -4.667,  1.667,   1.000,  -3.667,  -3.333,  3.333,  2.333,  -2.667,
                     -3.000,  7.000,   4.667,  -2.333,  -2.000,  15.000, 10.333, -1.333};
  m.azimuth_offset_deg = {1.4, -4.2, 1.4, -1.4, 1.4, -1.4, 4.2, -1.4, 1.4, -4.2, 1.4,  -1.4, 4.2, -1.4, 4.2,  -1.4,
                          1.4, -4.2, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4, 1.4, -1.4, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4};
  for (int s = 0; s < 32; ++s) m.firing_us[s] = 2.304 * (s / 2);
  m.ring = rank_elevations(m.elevation_deg, 32);
  return m;
}

const std::array<VelodyneModel, 3>& models() {
  static const std::array<VelodyneModel, 3> table = {make_hdl32e(), make_vlp16(), make_vlp32c()};
  return table;
}

}  // namespace

const VelodyneModel& velodyne_model(VelodyneModelId id) { return models()[std::size_t(id)]; }

const VelodyneModel* velodyne_model_by_option(std::string_view option) {
  for (const VelodyneModel& m : models()) {
    if (m.option == option) return &m;
  }
  return nullptr;
}

const VelodyneModel* velodyne_model_by_product(uint8_t product_id) {
  for (const VelodyneModel& m : models()) {
    if (m.product_id == product_id) return &m;
  }
  return nullptr;
}

std::string describe_product_id(uint8_t product_id) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", unsigned(product_id));
  const VelodyneModel* m = velodyne_model_by_product(product_id);
  return std::string(hex) + " (" + (m != nullptr ? std::string(m->name) : "not a model canyon decodes") + ")";
}

}  // namespace canyon::io_detail
