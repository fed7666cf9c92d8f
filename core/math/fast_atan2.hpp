#pragma once
// atan2 in float without a libm call, for the per-point azimuths of the LOAM family's scan lines: glibc's
// atan2f costs 20-40 ns a point, and with the range filter and the ring lookup already cheap it was the
// largest part of a scan's line assembly. An odd polynomial of degree 17 (a minimax fit of atan on [0, 1],
// approximation error 6e-9) after the usual octant reduction; its float evaluation stays within 3.5e-7 rad
// of the exact atan2, 1.5 ulps of pi (tests/math/test_fast_atan2.cpp measures it beside glibc's atan2f,
// which is within about 2.5e-7).
// Finite arguments; signed zeros and the axes give atan2's values, NaN gives NaN.
#include <math.h>

#include "core/math/host_device.hpp"

namespace canyon {

CANYON_HD float fast_atan2(float y, float x) {
  const float ax = fabsf(x), ay = fabsf(y);
  const float big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  // Both zero: a = 0 and the signs below give atan2(+-0, +-0); a NaN passes through the division.
  const float a = big == 0.0f ? 0.0f : small / big;
  const float q = a * a;
  float r = 2.456722781e-03f;
  r = r * q - 1.440135203e-02f;
  r = r * q + 3.978121281e-02f;
  r = r * q - 7.234856486e-02f;
  r = r * q + 1.049894616e-01f;
  r = r * q - 1.416122913e-01f;
  r = r * q + 1.998590678e-01f;
  r = r * q - 3.333259821e-01f;
  r = r * q + 9.999998808e-01f;
  r = r * a;
  if (ay > ax) r = 1.57079637f - r;
  if (signbit(x)) r = 3.14159274f - r;
  return signbit(y) ? -r : r;
}

}  // namespace canyon
