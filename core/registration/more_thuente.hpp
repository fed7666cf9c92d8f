#pragma once
// The More-Thuente line search (More and Thuente 1994) as NDT uses it (Magnusson 2009, Sec. 6.2.2; PCL 1.13):
// along a descent direction, a step satisfying the sufficient-decrease test phi(a) <= phi(0) + mu a phi'(0)
// and phi'(a) <= nu |phi'(0)|, with a at most step_max and at least step_min, in at most 10 trials.
#include <functional>

namespace canyon {

struct LineSearchPoint {
  double phi;   // the cost at the step
  double dphi;  // its derivative along the direction
};

struct LineSearchParams {
  double step_init;
  double step_max;
  double step_min;
  double mu = 1e-4;
  double nu = 0.9;
  int max_trials = 10;
};

// `evaluate(a)` returns phi and phi' at step a; phi0 must be a descent (dphi < 0). Returns the step taken;
// `trials` counts the evaluations after the first.
double more_thuente_step(const LineSearchPoint& at_zero, const LineSearchParams& params,
                         const std::function<LineSearchPoint(double)>& evaluate, int* trials = nullptr);

}  // namespace canyon
