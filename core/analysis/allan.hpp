#pragma once
// Overlapping Allan deviation (IEEE Std 952 / 1554 definition) of a uniformly sampled rate signal.
//
// The rate samples x_k (k = 0..N-1, period tau0) are integrated once, theta_j = tau0 * sum_{k<j}
// (x_k - mean); then for each cluster size m (tau = m * tau0)
//   AVAR(tau) = sum_{j=0}^{N-2m} (theta_{j+2m} - 2 theta_{j+m} + theta_j)^2 / (2 tau^2 (N-2m+1)).
// Each tau costs O(N); the cluster sizes are log-spaced, so a whole curve is O(N * K) with K the
// number of tau values (about 10 per decade). Removing the mean before integrating changes no
// AVAR value (the second difference cancels a ramp in theta) and keeps theta small, so double
// precision suffices for multi-hour records.
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace sins::analysis {

struct AllanOptions {
  /// Cluster sizes per decade of tau (log-spaced, rounded to distinct integers).
  int points_per_decade = 10;
  /// Smallest number of independent clusters N/m kept at the longest tau (>= 2). With fewer the
  /// estimate is too uncertain to read anything off.
  double min_clusters = 3.0;
  /// Called after each tau with the fraction done (0..1]; return false to stop (the curve is then
  /// returned with ok = false, cancelled = true and the points computed so far). May be empty.
  std::function<bool(double fraction)> progress;
};

/// One point of the curve. Confidence bounds use the simple approximation of the relative error
/// of an Allan deviation estimate, 1 / sqrt(2 (N/m - 1)) (IEEE Std 952 annex C, valid for
/// white-noise-like errors; it understates the uncertainty for random-walk noise), i.e. a
/// one-sigma band adev * (1 -/+ that).
struct AllanPoint {
  double tau_s = 0.0;           ///< averaging time, s
  std::size_t m = 0;            ///< cluster size, samples
  double adev = 0.0;            ///< Allan deviation, units of the input (e.g. rad/s)
  double adev_low = 0.0;        ///< lower one-sigma bound, same units
  double adev_high = 0.0;       ///< upper one-sigma bound, same units
  double relative_error = 0.0;  ///< 1 / sqrt(2 (N/m - 1))
};

struct AllanCurve {
  bool ok = false;
  std::string error;       ///< why not ok, in words
  bool cancelled = false;  ///< progress() asked to stop; points holds what was done
  double sample_period_s = 0.0;
  std::size_t sample_count = 0;
  std::vector<AllanPoint> points;  ///< ascending tau
};

/// Distinct log-spaced cluster sizes 1 <= m <= sample_count / min_clusters.
std::vector<std::size_t> logSpacedClusterSizes(std::size_t sample_count, int points_per_decade,
                                               double min_clusters);

/// Overlapping Allan deviation of `rate` sampled every `sample_period_s` seconds. Needs at least
/// 3 finite samples and a finite positive period; otherwise ok = false with the reason.
AllanCurve overlappingAllanDeviation(std::span<const double> rate, double sample_period_s,
                                     const AllanOptions& options = {});

}  // namespace sins::analysis
