#pragma once
// Smooth bumps used to build motions. bump(T): sin^2(pi t / T) on [0, T], zero elsewhere;
// value, first and second integrals are exact, so a rate or acceleration shaped like a bump has
// an analytic angle or velocity/position. sin^2 starts and ends with zero slope, so the derived
// jerk is continuous too.
#include <cmath>

#include "core/types/samples.hpp"

namespace sins::sim {

struct BumpIntegrals {
  double value = 0.0;  ///< sin^2(pi t/T)
  double i1 = 0.0;     ///< integral of value from 0 to t
  double i2 = 0.0;     ///< integral of i1 from 0 to t
};

/// sin^2 bump of duration T evaluated at t (t clamped to [0, T]; past T the integrals keep
/// growing linearly as they should: i1 = T/2, i2 = T^2/4 + T/2 (t - T)).
inline BumpIntegrals sinSquaredBump(double t, double T) {
  BumpIntegrals b;
  if (t <= 0.0)
    return b;
  if (t >= T) {
    b.i1 = 0.5 * T;
    b.i2 = 0.25 * T * T + 0.5 * T * (t - T);
    return b;
  }
  const double w = 2.0 * kPi / T;
  const double s = std::sin(kPi * t / T);
  b.value = s * s;
  b.i1 = 0.5 * t - std::sin(w * t) / (2.0 * w);
  b.i2 = 0.25 * t * t + (std::cos(w * t) - 1.0) / (2.0 * w * w);
  return b;
}

}  // namespace sins::sim
