#pragma once
// NDT's optimiser as PCL 1.13 runs it (Magnusson 2009, Algorithm 2): Newton's method on the full Hessian of
// the score in PCL's Euler chart (core/registration/euler_chart.hpp), the Newton step solved by SVD, its
// length chosen by the More-Thuente line search between epsilon/2 and step_size.
//
// Convergence: PCL 1.13 stops once the squared translation of a step is <= transformation_epsilon. Its steps
// are at most step_size (0.1) long, so at the usual epsilon of 0.01 that test passes after the first step
// whatever the distance still to go: on the HDL-32E pair PCL stops after one iteration, 40 cm from the
// optimum. canyon stops when the step itself is shorter than epsilon (Magnusson's test, ndt_omp's) and
// Newton's unclamped step is shorter than step_size (so a line search stalled at step_min along a poor
// direction is not taken for convergence), and reports `converged` only then, not at the iteration cap as
// PCL does. pcl_convergence restores
// PCL's test, so the PCL comparison test can run both programs under the same rule. canyon's epsilon is
// 0.001 (PCL's default is 0.1, and 0.01 the usual setting): on the synthetic street 0.01 left some frames
// 3 cm / 0.5 deg off (measured), 0.001 within 1.4 mm / 0.008 deg for two or three more iterations.
#include "core/registration/solver.hpp"

namespace canyon {

// `correspondence` carries the search mode and the score constants; the chart derivatives are set here.
RegistrationResult align_ndt(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                             const Eigen::Isometry3d& initial_guess, CorrespondenceParams correspondence,
                             const NdtSolverParams& params);

}  // namespace canyon
