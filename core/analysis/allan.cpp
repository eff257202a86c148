#include "core/analysis/allan.hpp"

#include <algorithm>
#include <cmath>

namespace sins::analysis {

std::vector<std::size_t> logSpacedClusterSizes(std::size_t sample_count, int points_per_decade,
                                               double min_clusters) {
  std::vector<std::size_t> sizes;
  if (sample_count < 3 || points_per_decade < 1)
    return sizes;
  // m <= (N - 1) / 2 always (at least two terms in the sum); min_clusters tightens it.
  const double by_clusters = static_cast<double>(sample_count) / std::max(2.0, min_clusters);
  const auto m_max = static_cast<std::size_t>(
      std::min(static_cast<double>((sample_count - 1) / 2), std::floor(by_clusters)));
  for (int i = 0;; ++i) {
    const double m_real = std::pow(10.0, static_cast<double>(i) / points_per_decade);
    const auto m = static_cast<std::size_t>(std::llround(m_real));
    if (m > m_max)
      break;
    if (sizes.empty() || m != sizes.back())
      sizes.push_back(m);
  }
  return sizes;
}

namespace {

// Sum over j of (theta[j+2m] - 2 theta[j+m] + theta[j])^2 for j = 0..count-1. Four accumulators
// give the compiler independent chains (and add slightly less rounding than one long sum).
double sumSquaredSecondDifferences(const double* theta, std::size_t m, std::size_t count) {
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  const double* a = theta;
  const double* b = theta + m;
  const double* c = theta + 2 * m;
  std::size_t j = 0;
  for (; j + 4 <= count; j += 4) {
    for (std::size_t u = 0; u < 4; ++u) {
      const double d = c[j + u] - 2.0 * b[j + u] + a[j + u];
      acc[u] += d * d;
    }
  }
  for (; j < count; ++j) {
    const double d = c[j] - 2.0 * b[j] + a[j];
    acc[0] += d * d;
  }
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

}  // namespace

AllanCurve overlappingAllanDeviation(std::span<const double> rate, double sample_period_s,
                                     const AllanOptions& options) {
  AllanCurve curve;
  curve.sample_period_s = sample_period_s;
  curve.sample_count = rate.size();
  if (!std::isfinite(sample_period_s) || sample_period_s <= 0.0) {
    curve.error = "sample period must be finite and positive";
    return curve;
  }
  if (rate.size() < 3) {
    curve.error =
        "need at least 3 samples for an Allan deviation, got " + std::to_string(rate.size());
    return curve;
  }
  double mean = 0.0;
  for (std::size_t k = 0; k < rate.size(); ++k) {
    if (!std::isfinite(rate[k])) {
      curve.error = "sample " + std::to_string(k) + " is not finite (NaN or Inf)";
      return curve;
    }
    mean += rate[k];
  }
  mean /= static_cast<double>(rate.size());

  const std::size_t n = rate.size();
  std::vector<double> theta(n + 1);
  theta[0] = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    theta[k + 1] = theta[k] + (rate[k] - mean) * sample_period_s;

  const std::vector<std::size_t> sizes =
      logSpacedClusterSizes(n, options.points_per_decade, options.min_clusters);
  curve.points.reserve(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::size_t m = sizes[i];
    const std::size_t terms = n - 2 * m + 1;
    const double tau = static_cast<double>(m) * sample_period_s;
    const double avar =
        sumSquaredSecondDifferences(theta.data(), m, terms) / (2.0 * tau * tau * terms);
    AllanPoint p;
    p.tau_s = tau;
    p.m = m;
    p.adev = std::sqrt(avar);
    const double clusters = static_cast<double>(n) / static_cast<double>(m);
    p.relative_error = 1.0 / std::sqrt(2.0 * std::max(clusters - 1.0, 1.0));
    p.adev_low = p.adev * std::max(0.0, 1.0 - p.relative_error);
    p.adev_high = p.adev * (1.0 + p.relative_error);
    curve.points.push_back(p);
    if (options.progress &&
        !options.progress(static_cast<double>(i + 1) / static_cast<double>(sizes.size()))) {
      curve.cancelled = true;
      break;
    }
  }
  if (curve.cancelled) {
    curve.error = "stopped before the curve was complete";
    return curve;
  }
  curve.ok = !curve.points.empty();
  if (!curve.ok)
    curve.error = "record too short for any averaging time";
  return curve;
}

}  // namespace sins::analysis
