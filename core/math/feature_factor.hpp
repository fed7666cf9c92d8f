#pragma once
// The point-to-line and point-to-plane residuals of the LOAM family (shared/docs/loam-family.md C.1-C.3),
// written once for every backend. A factor pairs one feature point p (sensor frame, measured at the
// fraction s of its sweep) with a line through a and b, or a plane n.x + d = 0 (|n| = 1).
//
// The point is moved by the pose interpolated over the sweep, T(s) = (Exp(s log R), s t) (loam_velodyne's
// TransformToStart, linear in the angles and the translation); s = 1 is the rigid case. With the update
// T <- T exp(dx), dx = (omega, v), the point moves by R(omega x p + v), so a scalar residual r(q) with
// gradient g has dr/domega = p x (R^T g) and dr/dv = R^T g; for an interpolated point both are scaled by s
// (first order in the sweep's rotation, as the originals' analytic Jacobians are).
#include <math.h>
#include <stdint.h>

#include "core/math/linear_system.hpp"
#include "core/math/rigid.hpp"

namespace canyon {

enum class FeatureFactorKind : uint8_t { kNone = 0, kLine = 1, kPlane = 2 };

struct FeatureFactor {
  Vec3f point;  // sensor frame
  float s;      // sweep fraction the point was measured at; 1 = rigid
  FeatureFactorKind kind;
  Vec3f a;  // line: a point on it; plane: the unit normal n
  Vec3f b;  // line: a second point; plane: b.x = d
};

// How residuals are weighted (C.2, C.3).
enum class FeatureWeighting : uint8_t {
  kNone,   // plain least squares
  kLoam,   // loam_velodyne: w = 1 - k|d| (edges), 1 - k|d| / sqrt(|q|) (planes), kept only if w > 0.1
  kHuber,  // A-LOAM, F-LOAM: Ceres' HuberLoss(delta)
};

struct FeatureCost {
  FeatureWeighting weighting = FeatureWeighting::kNone;
  float loam_gain = 1.8f;     // k: 1.8 in scan-to-scan odometry, 0.9 in mapping
  float huber_delta = 0.1f;
};

// A pose over a sweep: T at the sweep's end (s = 1) and the axis-angle of T's rotation, so that the pose at
// any s is cheap to form per point.
struct SweepPose {
  Rigidf T;
  Vec3f log_rotation;
};

CANYON_HD Vec3f transpose_mul(const Mat3<float>& R, Vec3f g) {
  return {R.m[0] * g.x + R.m[3] * g.y + R.m[6] * g.z, R.m[1] * g.x + R.m[4] * g.y + R.m[7] * g.z,
          R.m[2] * g.x + R.m[5] * g.y + R.m[8] * g.z};
}

// The sweep-interpolated pose of a point measured at s; s >= 1 gives T itself.
CANYON_HD Rigidf interpolate_pose(const SweepPose& pose, float s) {
  const Rigidf& T = pose.T;
  if (s >= 1.0f) return T;
  const Vec3f w = s * pose.log_rotation;
  const float theta = sqrtf(squared_norm(w));
  Rigidf out;
  // Rodrigues: R = I + sin(t)/t [w]x + (1 - cos(t))/t^2 [w]x^2, with its series near t = 0.
  const float A = theta < 1e-4f ? 1.0f - theta * theta / 6.0f : sinf(theta) / theta;
  const float B = theta < 1e-4f ? 0.5f - theta * theta / 24.0f : (1.0f - cosf(theta)) / (theta * theta);
  const float xx = w.x * w.x, yy = w.y * w.y, zz = w.z * w.z, xy = w.x * w.y, xz = w.x * w.z, yz = w.y * w.z;
  out.R.m[0] = 1.0f - B * (yy + zz);
  out.R.m[1] = -A * w.z + B * xy;
  out.R.m[2] = A * w.y + B * xz;
  out.R.m[3] = A * w.z + B * xy;
  out.R.m[4] = 1.0f - B * (xx + zz);
  out.R.m[5] = -A * w.x + B * yz;
  out.R.m[6] = -A * w.y + B * xz;
  out.R.m[7] = A * w.x + B * yz;
  out.R.m[8] = 1.0f - B * (xx + yy);
  out.t = s * T.t;
  return out;
}

// The residual of factor f at the moved point q and its gradient dr/dq. Returns false where the gradient
// is undefined (a point on its line, a degenerate line).
CANYON_HD bool feature_residual(const FeatureFactor& f, Vec3f q, float& r, Vec3f& g) {
  if (f.kind == FeatureFactorKind::kPlane) {
    r = dot(f.a, q) + f.b.x;
    g = f.a;
    return true;
  }
  // Distance to the line through a and b: |(q - a) x (q - b)| / |a - b|, gradient along the perpendicular.
  const Vec3f ab = f.b - f.a;
  const float len2 = squared_norm(ab);
  if (!(len2 > 0.0f)) return false;
  const Vec3f aq = q - f.a;
  const Vec3f perp = aq - (dot(aq, ab) / len2) * ab;
  r = sqrtf(squared_norm(perp));
  if (!(r > 0.0f)) return false;
  g = (1.0f / r) * perp;
  return true;
}

// The robust weight of residual r of a point at range `range` (C.2, C.3); 0 drops the residual.
CANYON_HD float feature_weight(const FeatureCost& cost, FeatureFactorKind kind, float r, float range) {
  const float d = fabsf(r);
  if (cost.weighting == FeatureWeighting::kLoam) {
    const float scale = kind == FeatureFactorKind::kPlane ? sqrtf(range) : 1.0f;
    const float w = 1.0f - cost.loam_gain * d / scale;
    return w > 0.1f && d != 0.0f ? w : 0.0f;
  }
  if (cost.weighting == FeatureWeighting::kHuber) return d <= cost.huber_delta ? 1.0f : cost.huber_delta / d;
  return 1.0f;
}

// Adds factor f's weighted J^T J, J^T r and cost at pose T to acc. loam_velodyne weights the row of A and
// the entry of b by w, so its normal equations carry w^2; Huber's IRLS weight enters once.
CANYON_HD void accumulate_feature_factor(const SweepPose& pose, const FeatureFactor& f, const FeatureCost& cost,
                                         LinearSystem6& acc) {
  if (f.kind == FeatureFactorKind::kNone) return;
  const Rigidf Ts = interpolate_pose(pose, f.s);
  const Vec3f q = apply(Ts, f.point);
  float r;
  Vec3f g;
  if (!feature_residual(f, q, r, g)) return;
  const float w1 = feature_weight(cost, f.kind, r, sqrtf(squared_norm(q)));
  if (w1 == 0.0f) return;
  const float w = cost.weighting == FeatureWeighting::kLoam ? w1 * w1 : w1;
  // J = s [p x R(s)^T g | R^T g]: the rotation turns by s omega at the point's pose, while the translation
  // s (t + R v) moves with the end pose's rotation R.
  const Vec3f h = transpose_mul(Ts.R, g);
  const Vec3f ht = f.s < 1.0f ? transpose_mul(pose.T.R, g) : h;
  const Vec3f rot = cross(f.point, h);
  const float s = f.s < 1.0f ? f.s : 1.0f;
  const float J[6] = {s * rot.x, s * rot.y, s * rot.z, s * ht.x, s * ht.y, s * ht.z};
  int idx = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) acc.H[idx++] += double(w * J[i] * J[j]);
    acc.b[i] += double(w * J[i] * r);
  }
  acc.error += double(w * r * r);
  acc.inliers += 1;
}

}  // namespace canyon
