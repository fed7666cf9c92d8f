#pragma once
// A rigid transform in the form the per-point kernels use: row-major rotation plus translation.
#include "core/math/vec.hpp"

namespace canyon {

template <typename T>
struct Rigid {
  Mat3<T> R;
  V3<T> t;
};
using Rigidf = Rigid<float>;

template <typename T> CANYON_HD V3<T> apply(const Rigid<T>& T_ab, V3<T> p_b) { return mul(T_ab.R, p_b) + T_ab.t; }

}  // namespace canyon
