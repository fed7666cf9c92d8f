#pragma once
// The registry of registration methods: one entry per method. The CLI's help, `canyon methods`,
// `canyon bench --methods all`, `canyon bench plan`, the README's method table (checked by a test) and the
// tests that loop over methods enumerate it, so a method added here appears everywhere without other edits.
// A backend maps (factor, target) to its kernel in one place (cpu/linearize.cpp, cuda/linearize.cu).
#include <string>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/registration/solver.hpp"

namespace canyon {

// Point-wise methods register whole (downsampled) scans through the frame step; feature-wise methods
// (the LOAM family) extract edges and planes from the scan lines and run core/odometry/feature_odometry.
enum class MethodFamily { kPointWise, kFeatureWise };

struct Method {
  std::string name;
  std::string paper_row;  // the row of Huang et al.'s Table 1 it reproduces
  std::string description;
  // needs_covariances, target, factor, solver and ndt_search describe a point-wise method's frame step;
  // a feature-wise entry leaves them at false / kKdTree / kPointToPoint / kGaussNewton / kDirect7 unread.
  bool needs_covariances;  // the `features` stage estimates per-point covariances
  TargetKind target;
  FactorKind factor;
  SolverKind solver;
  NdtSearch ndt_search;                 // NDT methods: the neighbour search unless ndt.search says otherwise
  std::vector<std::string> parameters;  // the config keys it reads beyond downsample, deskew and keyframes
  std::vector<std::string> backends;    // the backends that run it (core/backend/backend_names.hpp)
  MethodFamily family = MethodFamily::kPointWise;
  // A point-wise method whose odometry starts each frame from a feature-wise method's scan-to-scan motion
  // (core/odometry/feature_motion.hpp) instead of the constant-velocity guess: that method's name, or empty.
  std::string coarse;
  // Parameters the method sets over OdometryParams' defaults, as a JSON object of its keys (defaults_for in
  // core/odometry/params.hpp); a config file and the CLI's flags still override them. Empty for none.
  std::string defaults;
};

const std::vector<Method>& registered_methods();
// Throws InputError listing the known names.
const Method& find_method(const std::string& name);
bool is_point_wise(const Method& method);
std::vector<std::string> method_names();
bool runs_on(const Method& method, const std::string& backend);
// "icp, gicp, ..." for help texts and error messages.
std::string method_list();

}  // namespace canyon
