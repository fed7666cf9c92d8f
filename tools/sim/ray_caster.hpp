#pragma once
// Ray casting. Static geometry goes through Embree 3: the triangle meshes are built into one BVH once,
// and a firing sequence's rays are cast as 16-wide packets. Moving bodies are boxes, intersected
// analytically at each ray's own time, so nothing is rebuilt per firing.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tools/sim/scene.hpp"

namespace canyon::sim {

// One ray in world coordinates (unit direction).
struct WorldRay {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();
  float max_range = 0.0f;
};

struct SurfaceHit {
  float range = 0.0f;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit, either side
  float reflectivity = 0.0f;
  PointLabel label = PointLabel::kUnknown;
  bool moving = false;
  bool hit = false;
};

class RayCaster {
 public:
  static constexpr int kPacket = 16;

  explicit RayCaster(const StaticScene& scene);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // The nearest static surface along each of up to kPacket rays.
  void cast_static(const WorldRay* rays, int count, SurfaceHit* hits) const;

 private:
  struct GeometryInfo {
    PointLabel label;
    std::vector<float> reflectivity;  // per triangle
  };
  void* device_ = nullptr;                // RTCDevice
  void* scene_ = nullptr;                 // RTCScene
  std::vector<GeometryInfo> geometries_;  // by Embree geometry id
};

// A moving body placed for one firing sequence: its pose at the sequence start and its rigid velocity
// (linear and angular, world frame), so that at tau seconds later it sits at
// R(tau) = R + tau [w]x R, p(tau) = p + tau v (exact to O(tau^2), tau < 60 us).
struct PlacedBody {
  const BodyShape* shape = nullptr;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
  Eigen::Vector3f angular_velocity = Eigen::Vector3f::Zero();
};

// Intersects `ray` with the body as it is `tau` seconds after its placement; replaces `hit` when nearer.
void intersect_body(const PlacedBody& body, const WorldRay& ray, float tau, SurfaceHit& hit);

}  // namespace canyon::sim
