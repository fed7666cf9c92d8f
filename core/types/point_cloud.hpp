#pragma once
// The one point-cloud type of canyon: a structure of arrays on the host. Positions are float; every optional
// attribute is either empty or holds one entry per point.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math/vec.hpp"

namespace canyon {

// Class labels carried by simulated scans (and by any reader that finds a `label` field).
enum class PointLabel : uint8_t {
  kUnknown = 0,
  kStatic = 1,
  kGround = 2,
  kBuilding = 3,
  kVegetation = 4,
  kCar = 5,
  kBus = 6,
  kTruck = 7,
  kPedestrian = 8,
  kPole = 9,
};

struct PointCloud {
  std::vector<Vec3f> points;
  std::vector<float> intensity;
  std::vector<uint16_t> ring;
  std::vector<float> time;  // seconds from the scan's stamp
  std::vector<uint8_t> label;
  std::vector<uint8_t> moving;  // 1 where the point lies on a moving object
  std::vector<Sym3f> covariances;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_intensity() const { return !intensity.empty(); }
  bool has_ring() const { return !ring.empty(); }
  bool has_time() const { return !time.empty(); }
  bool has_label() const { return !label.empty(); }
  bool has_moving() const { return !moving.empty(); }
  bool has_covariances() const { return !covariances.empty(); }

  void reserve(std::size_t n);
  void resize(std::size_t n);  // resizes the positions and every attribute already present
};

// Throws std::invalid_argument naming `what` when an attribute's length differs from the point count.
void check_consistent(const PointCloud& cloud, const std::string& what);

// The points (with all their attributes) at the given indices, in that order.
PointCloud select(const PointCloud& cloud, const std::vector<std::size_t>& indices);

// Appends b's points to a; attributes present in only one of them are dropped.
void append(PointCloud& a, const PointCloud& b);

}  // namespace canyon
