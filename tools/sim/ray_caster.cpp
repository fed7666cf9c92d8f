#include "tools/sim/ray_caster.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/types/error.hpp"

namespace canyon::sim {
namespace {

RTCDevice as_device(void* p) { return static_cast<RTCDevice>(p); }
RTCScene as_scene(void* p) { return static_cast<RTCScene>(p); }

void check(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE)
    throw BackendError(std::string("Embree failed to ") + what + " (error " + std::to_string(int(error)) + ")");
}

}  // namespace

RayCaster::RayCaster(const StaticScene& scene) {
  // One build thread: Embree's parallel builders may order a BVH differently run to run, and a tie
  // between two triangles must resolve the same way every time for byte-identical output.
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device) throw BackendError("Embree could not create a device");
  device_ = device;
  RTCScene rtc_scene = rtcNewScene(device);
  scene_ = rtc_scene;
  rtcSetSceneFlags(rtc_scene, RTC_SCENE_FLAG_ROBUST);  // watertight: no ray slips between two triangles
  rtcSetSceneBuildQuality(rtc_scene, RTC_BUILD_QUALITY_HIGH);
  for (const StaticMesh& mesh : scene.meshes) {
    if (mesh.triangles.empty()) continue;
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), mesh.vertices.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), mesh.triangles.size()));
    check(device, "allocate geometry buffers");
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
      std::memcpy(vertices + 3 * k, mesh.vertices[k].data(), 3 * sizeof(float));
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
      std::memcpy(indices + 3 * k, mesh.triangles[k].data(), 3 * sizeof(uint32_t));
    rtcCommitGeometry(geometry);
    const unsigned id = rtcAttachGeometry(rtc_scene, geometry);
    rtcReleaseGeometry(geometry);
    if (geometries_.size() <= id) geometries_.resize(id + 1);
    geometries_[id] = {mesh.label, mesh.reflectivity};
  }
  rtcCommitScene(rtc_scene);
  check(device, "build the scene");
}

RayCaster::~RayCaster() {
  if (scene_) rtcReleaseScene(as_scene(scene_));
  if (device_) rtcReleaseDevice(as_device(device_));
}

void RayCaster::cast_static(const WorldRay* rays, int count, SurfaceHit* hits) const {
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacket];
  for (int i = 0; i < kPacket; ++i) {
    const bool live = i < count;
    const WorldRay& r = rays[live ? i : 0];
    valid[i] = live ? -1 : 0;
    packet.ray.org_x[i] = r.origin.x();
    packet.ray.org_y[i] = r.origin.y();
    packet.ray.org_z[i] = r.origin.z();
    packet.ray.dir_x[i] = r.direction.x();
    packet.ray.dir_y[i] = r.direction.y();
    packet.ray.dir_z[i] = r.direction.z();
    packet.ray.tnear[i] = 0.0f;
    packet.ray.tfar[i] = r.max_range;
    packet.ray.time[i] = 0.0f;
    packet.ray.mask[i] = 0xFFFFFFFFu;
    packet.ray.id[i] = unsigned(i);
    packet.ray.flags[i] = 0;
    packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // one fan of rays from one origin
  rtcIntersect16(valid, as_scene(scene_), &context, &packet);
  for (int i = 0; i < count; ++i) {
    SurfaceHit& h = hits[i];
    h = SurfaceHit{};
    const unsigned geometry = packet.hit.geomID[i];
    if (geometry == RTC_INVALID_GEOMETRY_ID) continue;
    const GeometryInfo& info = geometries_[geometry];
    h.hit = true;
    h.range = packet.ray.tfar[i];
    h.normal = Eigen::Vector3f(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]).normalized();
    h.reflectivity = info.reflectivity[packet.hit.primID[i]];
    h.label = info.label;
  }
}

void intersect_body(const PlacedBody& body, const WorldRay& ray, float tau, SurfaceHit& hit) {
  // Most rays pass far from the body: reject them on its bounding sphere first.
  const Eigen::Vector3f centre = body.position + tau * body.velocity;
  const Eigen::Vector3f to_centre = centre - ray.origin;
  const float along = to_centre.dot(ray.direction);
  const float radius = body.shape->bounding_radius;
  if (along < -radius || to_centre.squaredNorm() - along * along > radius * radius) return;
  const Eigen::Vector3f& w = body.angular_velocity;
  Eigen::Matrix3f w_hat;
  w_hat << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  const Eigen::Matrix3f R = body.rotation + tau * w_hat * body.rotation;
  const Eigen::Vector3f o = R.transpose() * (ray.origin - centre);
  const Eigen::Vector3f d = R.transpose() * ray.direction;
  for (const BoxPart& part : body.shape->parts) {
    const float best = hit.hit ? hit.range : ray.max_range;
    float t_near = 0.0f, t_far = best;
    int near_axis = -1;
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      const float lo = part.center[a] - part.half_extent[a] - o[a];
      const float hi = part.center[a] + part.half_extent[a] - o[a];
      if (std::abs(d[a]) < 1e-12f) {
        miss = lo > 0.0f || hi < 0.0f;
        continue;
      }
      float t0 = lo / d[a], t1 = hi / d[a];
      if (t0 > t1) std::swap(t0, t1);
      if (t0 > t_near) {
        t_near = t0;
        near_axis = a;
      }
      t_far = std::min(t_far, t1);
      miss = t_near > t_far;
    }
    if (miss || near_axis < 0 || t_near >= best) continue;  // missed, starts inside, or farther
    Eigen::Vector3f n_local = Eigen::Vector3f::Zero();
    n_local[near_axis] = 1.0f;
    hit.hit = true;
    hit.range = t_near;
    hit.normal = (R * n_local).normalized();
    hit.reflectivity = body.shape->reflectivity;
    hit.label = body.shape->label;
    hit.moving = true;
  }
}

}  // namespace canyon::sim
