#pragma once
// Reading the noise coefficients off an Allan deviation curve (IEEE Std 952 annex C):
//   white noise (angle / velocity random walk) N: slope -1/2, sigma(tau) = N / sqrt(tau), read at
//     tau = 1 s;
//   bias instability B: the flat minimum, sigma_min = B * sqrt(2 ln 2 / pi) = 0.664 B, with the
//     tau where it occurs. "Minimum" is where the curve first stops falling (local slope >= 0),
//     not the global minimum: a Gauss-Markov bias falls again after its bump;
//   rate random walk K: slope +1/2, sigma(tau) = K sqrt(tau / 3), read at tau = 3 s.
// Units follow the input: for a gyro in rad/s, N is in rad/sqrt(s), B in rad/s, K in rad/s/sqrt(s).
#include <cstddef>
#include <string>

#include "core/analysis/allan.hpp"

namespace sins::analysis {

inline constexpr double kBiasInstabilityFactor = 0.664;  ///< sqrt(2 ln 2 / pi)

/// One coefficient read off the curve.
struct NoiseCoefficient {
  bool valid = false;           ///< false: the curve does not show this noise term (see note)
  double value = 0.0;           ///< the coefficient (units above)
  double tau_s = 0.0;           ///< white: 1, RRW: 3, bias instability: tau at the minimum
  std::size_t points_used = 0;  ///< curve points that entered the fit
  double tau_from_s = 0.0;      ///< tau range of those points, s
  double tau_to_s = 0.0;
  std::string note;  ///< how it was obtained or why it is not valid
};

struct NoiseReadOff {
  NoiseCoefficient white;             ///< N: ARW (gyro) or VRW (accelerometer)
  NoiseCoefficient bias_instability;  ///< B
  NoiseCoefficient rate_random_walk;  ///< K (only where the record is long enough)
};

struct ReadOffOptions {
  /// A point belongs to a slope region when its local log-log slope is within this of the
  /// nominal slope (-1/2 or +1/2).
  double slope_tolerance = 0.1;
  /// Points with fewer independent clusters N/m than this are ignored by the slope fits.
  double min_clusters_for_fit = 8.0;
  /// When the slope never reaches 0 (no turning point inside the record), the flattest point
  /// still counts as the flat region if its slope is above -this.
  double flat_slope_tolerance = 0.2;
};

/// Reads N, B and K off `curve` (which must be ok). The slope fits average
/// log(sigma) -/+ 0.5 log(tau) over the points of the region, weighted by their cluster count,
/// which is a least-squares line of fixed slope.
NoiseReadOff readOffNoise(const AllanCurve& curve, const ReadOffOptions& options = {});

}  // namespace sins::analysis
