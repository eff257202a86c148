#include "core/analysis/allan_readoff.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace sins::analysis {
namespace {

// Local log-log slope at each point: central difference inside, one-sided at the ends.
std::vector<double> localSlopes(const std::vector<AllanPoint>& p) {
  const std::size_t n = p.size();
  std::vector<double> slope(n, 0.0);
  auto between = [&](std::size_t a, std::size_t b) {
    return (std::log(p[b].adev) - std::log(p[a].adev)) /
           (std::log(p[b].tau_s) - std::log(p[a].tau_s));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 < n ? i + 1 : n - 1;
    slope[i] = a == b ? 0.0 : between(a, b);
  }
  return slope;
}

// Fixed-slope line through the selected points: log(value) = weighted mean of
// log(adev) - slope * log(tau / tau_ref). Returns points used.
NoiseCoefficient fitFixedSlope(const AllanCurve& curve, const std::vector<double>& slopes,
                               std::size_t from, std::size_t to, double nominal_slope,
                               double tau_ref, const ReadOffOptions& options) {
  NoiseCoefficient c;
  c.tau_s = tau_ref;
  double weighted_log = 0.0;
  double weight_sum = 0.0;
  for (std::size_t i = from; i <= to && i < curve.points.size(); ++i) {
    const AllanPoint& p = curve.points[i];
    const double clusters = static_cast<double>(curve.sample_count) / static_cast<double>(p.m);
    if (clusters < options.min_clusters_for_fit || p.adev <= 0.0)
      continue;
    if (std::abs(slopes[i] - nominal_slope) > options.slope_tolerance)
      continue;
    const double w = 2.0 * (clusters - 1.0);  // 1 / relative variance of the estimate
    weighted_log += w * (std::log(p.adev) - nominal_slope * std::log(p.tau_s / tau_ref));
    weight_sum += w;
    if (c.points_used == 0)
      c.tau_from_s = p.tau_s;
    c.tau_to_s = p.tau_s;
    ++c.points_used;
  }
  if (c.points_used > 0) {
    c.value = std::exp(weighted_log / weight_sum);
    c.valid = true;
  }
  return c;
}

}  // namespace

NoiseReadOff readOffNoise(const AllanCurve& curve, const ReadOffOptions& options) {
  NoiseReadOff r;
  const std::vector<AllanPoint>& p = curve.points;
  if (!curve.ok || p.size() < 3) {
    const std::string why = curve.ok ? "curve has fewer than 3 points" : "no Allan curve";
    r.white.note = r.bias_instability.note = r.rate_random_walk.note = why;
    return r;
  }
  for (const AllanPoint& q : p) {
    if (!(q.adev > 0.0)) {
      r.white.note = r.bias_instability.note = r.rate_random_walk.note =
          "curve has a zero Allan deviation (constant signal)";
      return r;
    }
  }
  const std::vector<double> slopes = localSlopes(p);
  const double min_clusters = options.min_clusters_for_fit;
  auto eligible = [&](std::size_t i) {
    return static_cast<double>(curve.sample_count) / static_cast<double>(p[i].m) >= min_clusters;
  };

  // Bias instability: where the curve stops falling (first local slope >= 0, taking the lower
  // neighbour), else the flattest point. Only points with enough clusters count.
  NoiseCoefficient& b = r.bias_instability;
  std::size_t i_flat = p.size();
  for (std::size_t i = 0; i < p.size() && eligible(i); ++i) {
    if (slopes[i] >= 0.0) {
      i_flat = i;
      break;
    }
  }
  std::size_t i_min = 0;
  if (i_flat < p.size()) {
    i_min = i_flat;
    for (std::size_t i = i_flat == 0 ? 0 : i_flat - 1; i <= i_flat + 1 && i < p.size(); ++i) {
      if (eligible(i) && p[i].adev < p[i_min].adev)
        i_min = i;
    }
    b.valid = true;
    b.note = "flat minimum / 0.664";
  } else {
    for (std::size_t i = 1; i < p.size() && eligible(i); ++i) {
      if (slopes[i] > slopes[i_min])
        i_min = i;
    }
    b.valid = slopes[i_min] >= -options.flat_slope_tolerance;
    char text[160];
    std::snprintf(text, sizeof text,
                  b.valid
                      ? "flattest point (slope %.2f) / 0.664"
                      : "curve still falls (flattest slope %.2f): record too short, upper bound",
                  slopes[i_min]);
    b.note = text;
  }
  b.value = p[i_min].adev / kBiasInstabilityFactor;
  b.tau_s = p[i_min].tau_s;
  b.tau_from_s = b.tau_to_s = b.tau_s;
  b.points_used = 1;

  // White noise: slope -1/2 before the minimum, read at tau = 1 s.
  r.white = fitFixedSlope(curve, slopes, 0, i_min, -0.5, 1.0, options);
  if (r.white.valid) {
    r.white.note = "slope -1/2 fit, read at tau = 1 s";
  } else {
    r.white.value = p.front().adev * std::sqrt(p.front().tau_s);
    r.white.tau_from_s = r.white.tau_to_s = p.front().tau_s;
    r.white.note = "no slope -1/2 region; value from the shortest tau is an upper bound";
  }

  // Rate random walk: slope +1/2 after the minimum, read at tau = 3 s; needs two points.
  if (r.bias_instability.valid)
    r.rate_random_walk = fitFixedSlope(curve, slopes, i_min, p.size() - 1, 0.5, 3.0, options);
  if (r.rate_random_walk.points_used >= 2) {
    r.rate_random_walk.note = "slope +1/2 fit, read at tau = 3 s";
  } else {
    r.rate_random_walk = NoiseCoefficient{};
    r.rate_random_walk.tau_s = 3.0;
    r.rate_random_walk.note = "record too short: no slope +1/2 region after the minimum";
  }
  return r;
}

}  // namespace sins::analysis
