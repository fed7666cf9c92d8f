#include "core/registration/more_thuente.hpp"

#include <algorithm>
#include <cmath>

namespace canyon {
namespace {

// One end of the interval of uncertainty: step, value and derivative.
struct End {
  double a, f, g;
};

// The minimiser of the cubic interpolating values and derivatives at the interval end e and the trial t.
double cubic_minimizer(const End& e, const End& t) {
  if (t.a == e.a) return t.a;
  const double z = 3.0 * (t.f - e.f) / (t.a - e.a) - t.g - e.g;
  const double w = std::sqrt(std::max(z * z - t.g * e.g, 0.0));
  return e.a + (t.a - e.a) * (w - e.g - z) / (t.g - e.g + 2.0 * w);
}

// More and Thuente's trial value selection, cases 1-4 of Sec. 4, for the interval (l, u) and the trial t.
double next_trial(const End& l, const End& u, const End& t) {
  if (t.a == l.a && t.a == u.a) return t.a;
  const double a_c_lt = t.a != l.a ? cubic_minimizer(l, t) : t.a;
  if (t.a != l.a && t.f > l.f) {  // case 1: higher value: the minimum is bracketed, stay near l
    const double a_q = l.a - 0.5 * (l.a - t.a) * l.g / (l.g - (l.f - t.f) / (l.a - t.a));
    return std::fabs(a_c_lt - l.a) < std::fabs(a_q - l.a) ? a_c_lt : 0.5 * (a_q + a_c_lt);
  }
  if (t.a != l.a && t.g * l.g < 0) {  // case 2: derivatives of opposite sign
    const double a_s = l.a - (l.a - t.a) / (l.g - t.g) * l.g;
    return std::fabs(a_c_lt - t.a) >= std::fabs(a_s - t.a) ? a_c_lt : a_s;
  }
  if (t.a != l.a && std::fabs(t.g) <= std::fabs(l.g)) {  // case 3: derivative shrinks in magnitude
    const double a_s = l.a - (l.a - t.a) / (l.g - t.g) * l.g;
    const double next = std::fabs(a_c_lt - t.a) < std::fabs(a_s - t.a) ? a_c_lt : a_s;
    return t.a > l.a ? std::min(t.a + 0.66 * (u.a - t.a), next) : std::max(t.a + 0.66 * (u.a - t.a), next);
  }
  return cubic_minimizer(u, t);  // case 4
}

// The interval update of Sec. 2; true when the interval has closed.
bool update_interval(End& l, End& u, const End& t) {
  if (t.f > l.f) {
    u = t;
    return false;
  }
  if (t.g * (l.a - t.a) > 0) {
    l = t;
    return false;
  }
  if (t.g * (l.a - t.a) < 0) {
    u = l;
    l = t;
    return false;
  }
  return true;
}

}  // namespace

double more_thuente_step(const LineSearchPoint& at_zero, const LineSearchParams& p,
                         const std::function<LineSearchPoint(double)>& evaluate, int* trials) {
  const double phi0 = at_zero.phi, dphi0 = at_zero.dphi;
  // The auxiliary function psi(a) = phi(a) - phi(0) - mu phi'(0) a, used until the interval brackets a
  // point where psi <= 0 and psi' >= 0.
  auto psi = [&](double a, double phi) { return phi - phi0 - p.mu * dphi0 * a; };
  auto dpsi = [&](double dphi) { return dphi - p.mu * dphi0; };
  End l{0.0, psi(0.0, phi0), dpsi(dphi0)};
  End u = l;
  bool closed = p.step_max < p.step_min;
  bool open = true;
  double a = std::clamp(p.step_init, p.step_min, p.step_max);
  LineSearchPoint at = evaluate(a);
  int n = 0;
  while (!closed && n < p.max_trials && !(psi(a, at.phi) <= 0 && at.dphi <= -p.nu * dphi0)) {
    const End t = open ? End{a, psi(a, at.phi), dpsi(at.dphi)} : End{a, at.phi, at.dphi};
    const double next = std::clamp(next_trial(l, u, t), p.step_min, p.step_max);
    // A trial clamped back onto the step just evaluated would give the same values, the same interval and
    // so the same trial again until the trials run out (PCL spends all ten of them so whenever a Newton
    // step shorter than step_min ends a registration): the answer is that step.
    if (next == a) break;
    a = next;
    at = evaluate(a);
    ++n;
    if (open && psi(a, at.phi) <= 0 && dpsi(at.dphi) >= 0) {
      // From here on the interval holds phi itself: shift the ends back from psi (phi = psi + phi(0) +
      // mu phi'(0) a, as More and Thuente write it).
      open = false;
      l.f += phi0 + p.mu * dphi0 * l.a;
      l.g += p.mu * dphi0;
      u.f += phi0 + p.mu * dphi0 * u.a;
      u.g += p.mu * dphi0;
    }
    closed = update_interval(l, u, open ? End{a, psi(a, at.phi), dpsi(at.dphi)} : End{a, at.phi, at.dphi});
  }
  if (trials) *trials = n;
  return a;
}

}  // namespace canyon
