#pragma once
// numpy in and out. Arrays given to canyon are checked here, and a wrong shape or dtype is a ValueError
// naming the argument and what it should be. Arrays canyon gives back are views of memory a Python object
// owns (a Scan, a Sequence) wherever that memory does not move; small results (poses) are new arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/io/scan_io.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::python {

namespace py = pybind11;

// A scan as read from a file or a recording, with what the reader dropped.
struct Scan {
  PointCloud cloud;
  ScanReadReport report;
};

// The cloud a Python argument names: a Scan as it is (no copy, every attribute), or an (N, 3) float32 or
// float64 array (any strides) copied once into canyon's cloud, rows with a NaN or Inf coordinate dropped
// with a RuntimeWarning, as the CLI's readers drop them. `times`, (N,) seconds from the scan's stamp,
// goes with an array only.
class CloudArgument {
 public:
  CloudArgument(py::handle points, py::handle times, const std::string& name);
  const PointCloud& cloud() const { return scan_ ? scan_->cloud : owned_; }

 private:
  const Scan* scan_ = nullptr;
  PointCloud owned_;
};

// A view of `size` rows of `columns` T (0: a 1-d array) at `data`, kept alive by `owner`.
template <typename T>
py::array_t<T> view(const T* data, std::size_t size, std::size_t columns, py::handle owner) {
  if (columns == 0) return py::array_t<T>({py::ssize_t(size)}, {py::ssize_t(sizeof(T))}, data, owner);
  return py::array_t<T>({py::ssize_t(size), py::ssize_t(columns)},
                        {py::ssize_t(columns * sizeof(T)), py::ssize_t(sizeof(T))}, data, owner);
}
// A view of an attribute, None when the cloud lacks it.
template <typename T>
py::object attribute(const std::vector<T>& values, py::handle owner) {
  if (values.empty()) return py::none();
  return view(values.data(), values.size(), 0, owner);
}

py::array_t<double> to_array(const Eigen::MatrixXd& matrix);
// (N, 4, 4) float64.
py::array_t<double> to_array(const Trajectory& trajectory);
// A 4x4 rigid transform (float32 or float64, last row 0 0 0 1).
Eigen::Isometry3d pose_from(py::handle matrix, const std::string& name);
// (N, 4, 4) poses with (N,) stamps; stamps None gives 0, 1, 2, ... as a KITTI file does.
Trajectory trajectory_from(py::handle poses, py::handle stamps, const std::string& name);

}  // namespace canyon::python
