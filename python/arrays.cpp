#include "python/arrays.hpp"

#include <cmath>
#include <cstring>

namespace canyon::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// `obj` as a float32 or float64 array of `shape` (-1: any length, at least 1). Lists are converted.
py::array float_array(py::handle obj, const std::string& name, const std::vector<py::ssize_t>& shape,
                      const std::string& expected) {
  const std::string prefix = name + ": expected " + expected + " of float32 or float64, got ";
  if (obj.is_none()) throw py::value_error(prefix + "None");
  py::array a = py::array::ensure(obj);
  // numpy makes a 0-d array of anything (a string, a number); name what was given instead.
  if (!a || (a.ndim() == 0 && !py::isinstance<py::array>(obj))) {
    throw py::value_error(prefix + std::string(py::str(py::type::of(obj))));
  }
  bool fits = a.ndim() == py::ssize_t(shape.size());
  for (std::size_t i = 0; fits && i < shape.size(); ++i) fits = shape[i] < 0 || a.shape(i) == shape[i];
  if (!fits) throw py::value_error(prefix + "shape " + shape_text(a));
  if (!py::isinstance<py::array_t<float>>(a) && !py::isinstance<py::array_t<double>>(a)) {
    throw py::value_error(prefix + "dtype " + std::string(py::str(a.dtype())));
  }
  if (a.size() == 0) throw py::value_error(prefix + "an empty array, shape " + shape_text(a));
  return a;
}

// Copies the finite rows, with their times when there are any; returns the rows dropped.
template <typename T>
std::size_t copy_rows(const py::array& points, const std::vector<float>& times, PointCloud& cloud) {
  const auto p = points.unchecked<T, 2>();
  cloud.points.reserve(std::size_t(p.shape(0)));
  cloud.time.reserve(times.size());
  std::size_t dropped = 0;
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    // Finite after the cast: a float64 beyond float's range is no point either.
    const Vec3f q{float(p(i, 0)), float(p(i, 1)), float(p(i, 2))};
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
      ++dropped;
      continue;
    }
    cloud.points.push_back(q);
    if (!times.empty()) cloud.time.push_back(times[std::size_t(i)]);
  }
  return dropped;
}

// A float is Inf or NaN exactly when its exponent bits are all ones; in integers the loop vectorizes.
bool all_finite(const float* values, std::size_t n) {
  constexpr uint32_t kExponent = 0x7f800000u;
  uint32_t nonfinite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    uint32_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    nonfinite |= uint32_t((bits & kExponent) == kExponent);
  }
  return nonfinite == 0;
}

// A C-contiguous float32 array already has Vec3f's layout: when every row is finite (a sensor's scan, almost
// always), one block copy; the row loop above costs ~0.5 ms for a 64k-point scan.
bool copy_block(const py::array& points, std::vector<float>& times, PointCloud& cloud) {
  static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f is three packed floats");
  if (!py::isinstance<py::array_t<float>>(points) || !(points.flags() & py::array::c_style)) return false;
  const auto* values = static_cast<const float*>(points.data());
  const std::size_t n = std::size_t(points.shape(0));
  if (!all_finite(values, 3 * n)) return false;
  cloud.points.resize(n);
  std::memcpy(cloud.points.data(), values, n * sizeof(Vec3f));
  cloud.time = std::move(times);
  return true;
}

// (N,) seconds as float, canyon's type for a point's time, checked in one pass.
template <typename T>
std::vector<float> seconds_from(const py::array& times) {
  const auto t = times.unchecked<T, 1>();
  std::vector<float> seconds(std::size_t(t.shape(0)));
  bool finite = true;
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    finite &= std::isfinite(t(i));
    seconds[std::size_t(i)] = float(t(i));
  }
  for (py::ssize_t i = 0; !finite && i < t.shape(0); ++i) {
    if (!std::isfinite(t(i))) throw py::value_error("times: not finite at row " + std::to_string(i));
  }
  return seconds;
}

Eigen::Isometry3d rigid(const Eigen::Matrix4d& M, const std::string& name) {
  if (!M.allFinite()) throw py::value_error(name + ": not finite");
  if (!M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw py::value_error(name + ": the last row of a rigid transform is 0 0 0 1");
  }
  Eigen::Isometry3d T;
  T.matrix() = M;
  T.matrix().row(3) << 0, 0, 0, 1;
  return T;
}

}  // namespace

CloudArgument::CloudArgument(py::handle points, py::handle times, const std::string& name) {
  if (py::isinstance<Scan>(points)) {
    if (!times.is_none()) throw py::value_error("times: a Scan carries its own times; pass times with an array");
    scan_ = &points.cast<const Scan&>();
    return;
  }
  const py::array p = float_array(points, name, {-1, 3}, "a Scan or an (N, 3) array");
  std::vector<float> seconds;
  if (!times.is_none()) {
    const py::array t =
        float_array(times, "times", {p.shape(0)}, "an (N,) array of seconds, N = " + std::to_string(p.shape(0)) + ",");
    seconds = py::isinstance<py::array_t<float>>(t) ? seconds_from<float>(t) : seconds_from<double>(t);
  }
  if (copy_block(p, seconds, owned_)) return;
  const std::size_t dropped = py::isinstance<py::array_t<float>>(p) ? copy_rows<float>(p, seconds, owned_)
                                                                     : copy_rows<double>(p, seconds, owned_);
  if (dropped > 0) {
    const std::string message = "canyon: " + name + ": dropped " + std::to_string(dropped) + " of " +
                                std::to_string(p.shape(0)) + " points (NaN/Inf)";
    if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) != 0) throw py::error_already_set();
  }
}

py::array_t<double> to_array(const Eigen::MatrixXd& matrix) {
  py::array_t<double> a({py::ssize_t(matrix.rows()), py::ssize_t(matrix.cols())});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < m.shape(0); ++r) {
    for (py::ssize_t c = 0; c < m.shape(1); ++c) m(r, c) = matrix(r, c);
  }
  return a;
}

py::array_t<double> to_array(const Trajectory& trajectory) {
  py::array_t<double> a({py::ssize_t(trajectory.size()), py::ssize_t(4), py::ssize_t(4)});
  auto m = a.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < m.shape(0); ++i) {
    const Eigen::Matrix4d& T = trajectory.poses[std::size_t(i)].matrix();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m(i, r, c) = T(r, c);
    }
  }
  return a;
}

Eigen::Isometry3d pose_from(py::handle matrix, const std::string& name) {
  const auto m = py::array_t<double>::ensure(float_array(matrix, name, {4, 4}, "a 4x4 array"));
  const auto v = m.unchecked<2>();
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) M(r, c) = v(r, c);
  }
  return rigid(M, name);
}

Trajectory trajectory_from(py::handle poses, py::handle stamps, const std::string& name) {
  const auto p = py::array_t<double>::ensure(float_array(poses, name, {-1, 4, 4}, "an (N, 4, 4) array"));
  const auto v = p.unchecked<3>();
  const py::ssize_t n = v.shape(0);
  std::vector<double> seconds;
  if (!stamps.is_none()) {
    const auto s = py::array_t<double>::ensure(
        float_array(stamps, name + "_stamps", {n}, "an (N,) array of seconds, N = " + std::to_string(n) + ","));
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.at(i))) throw py::value_error(name + "_stamps: not finite at " + std::to_string(i));
      seconds.push_back(s.at(i));
    }
  }
  Trajectory trajectory;
  for (py::ssize_t i = 0; i < n; ++i) {
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) M(r, c) = v(i, r, c);
    }
    trajectory.push_back(seconds.empty() ? double(i) : seconds[std::size_t(i)],
                         rigid(M, name + "[" + std::to_string(i) + "]"));
  }
  return trajectory;
}

}  // namespace canyon::python
