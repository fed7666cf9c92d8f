#pragma once
// Plain 3-vectors and 3x3 matrices that both nvcc and the host compiler handle without Eigen.
#include "core/math/host_device.hpp"

namespace canyon {

// Symmetric 3x3 stored as its upper triangle: xx xy xz yy yz zz.
template <typename T>
struct Sym3 {
  T xx, xy, xz, yy, yz, zz;
};
using Sym3f = Sym3<float>;
using Sym3d = Sym3<double>;

// Row-major 3x3.
template <typename T>
struct Mat3 {
  T m[9];
};

template <typename T>
struct V3 {
  T x, y, z;
};
using Vec3f = V3<float>;
using Vec3d = V3<double>;

template <typename T> CANYON_HD V3<T> v3(T x, T y, T z) { return V3<T>{x, y, z}; }
template <typename T> CANYON_HD V3<T> operator+(V3<T> a, V3<T> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <typename T> CANYON_HD V3<T> operator-(V3<T> a, V3<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <typename T> CANYON_HD V3<T> operator*(T s, V3<T> a) { return {s * a.x, s * a.y, s * a.z}; }
template <typename T> CANYON_HD T dot(V3<T> a, V3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <typename T> CANYON_HD T squared_norm(V3<T> a) { return dot(a, a); }
template <typename T> CANYON_HD V3<T> cross(V3<T> a, V3<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <typename T, typename U> CANYON_HD V3<T> cast_v3(V3<U> p) { return {T(p.x), T(p.y), T(p.z)}; }

template <typename T> CANYON_HD V3<T> mul(const Mat3<T>& A, V3<T> v) {
  return {A.m[0] * v.x + A.m[1] * v.y + A.m[2] * v.z, A.m[3] * v.x + A.m[4] * v.y + A.m[5] * v.z,
          A.m[6] * v.x + A.m[7] * v.y + A.m[8] * v.z};
}

template <typename T> CANYON_HD V3<T> mul(const Sym3<T>& S, V3<T> v) {
  return {S.xx * v.x + S.xy * v.y + S.xz * v.z, S.xy * v.x + S.yy * v.y + S.yz * v.z,
          S.xz * v.x + S.yz * v.y + S.zz * v.z};
}

template <typename T> CANYON_HD Sym3<T> operator+(const Sym3<T>& a, const Sym3<T>& b) {
  return {a.xx + b.xx, a.xy + b.xy, a.xz + b.xz, a.yy + b.yy, a.yz + b.yz, a.zz + b.zz};
}

template <typename T> CANYON_HD Sym3<T> scaled(const Sym3<T>& a, T s) {
  return {a.xx * s, a.xy * s, a.xz * s, a.yy * s, a.yz * s, a.zz * s};
}

template <typename T, typename U> CANYON_HD Sym3<T> cast_sym(const Sym3<U>& a) {
  return {T(a.xx), T(a.xy), T(a.xz), T(a.yy), T(a.yz), T(a.zz)};
}

// R * S * R^T, the covariance S seen through the rotation R.
template <typename T> CANYON_HD Sym3<T> rotate(const Mat3<T>& R, const Sym3<T>& S) {
  const V3<T> c0 = mul(S, V3<T>{R.m[0], R.m[1], R.m[2]});
  const V3<T> c1 = mul(S, V3<T>{R.m[3], R.m[4], R.m[5]});
  const V3<T> c2 = mul(S, V3<T>{R.m[6], R.m[7], R.m[8]});
  const V3<T> r0{R.m[0], R.m[1], R.m[2]}, r1{R.m[3], R.m[4], R.m[5]}, r2{R.m[6], R.m[7], R.m[8]};
  return {dot(r0, c0), dot(r0, c1), dot(r0, c2), dot(r1, c1), dot(r1, c2), dot(r2, c2)};
}

template <typename T> CANYON_HD T determinant(const Sym3<T>& S) {
  return S.xx * (S.yy * S.zz - S.yz * S.yz) - S.xy * (S.xy * S.zz - S.yz * S.xz) +
         S.xz * (S.xy * S.yz - S.yy * S.xz);
}

// Inverse by the adjugate; returns false (and leaves out untouched) when the matrix is numerically singular.
template <typename T> CANYON_HD bool inverse(const Sym3<T>& S, Sym3<T>& out) {
  const T c_xx = S.yy * S.zz - S.yz * S.yz;
  const T c_xy = S.xz * S.yz - S.xy * S.zz;
  const T c_xz = S.xy * S.yz - S.xz * S.yy;
  const T det = S.xx * c_xx + S.xy * c_xy + S.xz * c_xz;
  const T scale = S.xx + S.yy + S.zz;
  if (!(det > T(1e-12) * scale * scale * scale)) return false;
  const T inv = T(1) / det;
  out.xx = c_xx * inv;
  out.xy = c_xy * inv;
  out.xz = c_xz * inv;
  out.yy = (S.xx * S.zz - S.xz * S.xz) * inv;
  out.yz = (S.xy * S.xz - S.xx * S.yz) * inv;
  out.zz = (S.xx * S.yy - S.xy * S.xy) * inv;
  return true;
}

}  // namespace canyon
