#include "core/types/point_cloud.hpp"

#include <stdexcept>

namespace canyon {
namespace {

template <typename T>
void resize_if_present(std::vector<T>& v, std::size_t n) {
  if (!v.empty()) v.resize(n);
}

template <typename T>
void check_length(const std::vector<T>& v, std::size_t n, const char* field, const std::string& what) {
  if (!v.empty() && v.size() != n) {
    throw std::invalid_argument(what + ": field '" + field + "' has " + std::to_string(v.size()) +
                                " entries for " + std::to_string(n) + " points");
  }
}

template <typename T>
void select_into(const std::vector<T>& in, const std::vector<std::size_t>& idx, std::vector<T>& out) {
  if (in.empty()) return;
  out.resize(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i) out[i] = in[idx[i]];
}

template <typename T>
void append_attribute(std::vector<T>& a, const std::vector<T>& b, std::size_t a_points, std::size_t b_points) {
  const bool a_has = a_points == 0 || !a.empty();
  const bool b_has = b_points == 0 || !b.empty();
  if (a_has && b_has) {
    a.insert(a.end(), b.begin(), b.end());
  } else {
    a.clear();
  }
}

}  // namespace

void PointCloud::reserve(std::size_t n) {
  points.reserve(n);
}

void PointCloud::resize(std::size_t n) {
  points.resize(n);
  resize_if_present(intensity, n);
  resize_if_present(ring, n);
  resize_if_present(time, n);
  resize_if_present(label, n);
  resize_if_present(moving, n);
  resize_if_present(covariances, n);
}

void check_consistent(const PointCloud& cloud, const std::string& what) {
  const std::size_t n = cloud.size();
  check_length(cloud.intensity, n, "intensity", what);
  check_length(cloud.ring, n, "ring", what);
  check_length(cloud.time, n, "time", what);
  check_length(cloud.label, n, "label", what);
  check_length(cloud.moving, n, "moving", what);
  check_length(cloud.covariances, n, "covariance", what);
}

PointCloud select(const PointCloud& cloud, const std::vector<std::size_t>& indices) {
  PointCloud out;
  select_into(cloud.points, indices, out.points);
  select_into(cloud.intensity, indices, out.intensity);
  select_into(cloud.ring, indices, out.ring);
  select_into(cloud.time, indices, out.time);
  select_into(cloud.label, indices, out.label);
  select_into(cloud.moving, indices, out.moving);
  select_into(cloud.covariances, indices, out.covariances);
  return out;
}

void append(PointCloud& a, const PointCloud& b) {
  const std::size_t na = a.size(), nb = b.size();
  append_attribute(a.intensity, b.intensity, na, nb);
  append_attribute(a.ring, b.ring, na, nb);
  append_attribute(a.time, b.time, na, nb);
  append_attribute(a.label, b.label, na, nb);
  append_attribute(a.moving, b.moving, na, nb);
  append_attribute(a.covariances, b.covariances, na, nb);
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
}

}  // namespace canyon
