#include "tests/registration/pcl_ndt_reference.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/ndt.h>

namespace canyon::test {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_cloud(const std::vector<float>& xyz) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) cloud->push_back(pcl::PointXYZ(xyz[i], xyz[i + 1], xyz[i + 2]));
  return cloud;
}

}  // namespace

PclNdtResult pcl_ndt(const std::vector<float>& target_xyz, const std::vector<float>& source_xyz,
                     const PclNdtSettings& settings) {
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
  ndt.setResolution(float(settings.resolution));
  ndt.setStepSize(settings.step_size);
  ndt.setTransformationEpsilon(settings.transformation_epsilon);
  ndt.setMaximumIterations(settings.max_iterations);
  ndt.setInputTarget(to_cloud(target_xyz));
  ndt.setInputSource(to_cloud(source_xyz));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  ndt.align(aligned);
  PclNdtResult out;
  const Eigen::Matrix4f T = ndt.getFinalTransformation();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.T_target_source[4 * r + c] = T(r, c);
  out.transformation_probability = ndt.getTransformationLikelihood();
  out.iterations = ndt.getFinalNumIteration();
  out.converged = ndt.hasConverged();
  return out;
}

}  // namespace canyon::test
