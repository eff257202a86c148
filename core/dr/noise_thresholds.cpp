#include "core/dr/noise_thresholds.hpp"

#include <algorithm>
#include <cmath>

namespace sins::dr {

DeadReckoningParams withMeasuredNoise(const DeadReckoningParams& params,
                                      const MeasuredImuNoise& noise) {
  DeadReckoningParams p = params;
  const double sa = noise.acc_sigma_m_s2;
  const double sg = noise.gyro_sigma_rad_s;
  const double dt = noise.sample_interval_s;
  if (!(sa > 0.0) || !(sg > 0.0) || !(dt > 0.0) || !std::isfinite(sa + sg + dt))
    return p;
  // "Acceleration unchanged": the low-passed a_n is compared with its value at the start of the
  // run; a first-order low-pass of white noise has variance sigma^2 dt / (2 tau), and the
  // difference of two such values twice that.
  const double tau = p.acc_unchanged_smoothing_s;
  const double smoothed = tau > 0.0 ? sa * std::sqrt(std::min(1.0, dt / (2.0 * tau))) : sa;
  const double unchanged_band = kNoiseBandSigmas * std::sqrt(2.0) * smoothed;
  p.acc_unchanged_threshold_m_s2 = std::max(p.acc_unchanged_threshold_m_s2, unchanged_band);
  // "Velocity unchanged": the free-running velocity's random walk over the rule's duration.
  const double vel_walk = sa * std::sqrt(dt * std::max(p.vel_unchanged_duration_s, 0.0));
  p.vel_unchanged_threshold_m_s =
      std::max(p.vel_unchanged_threshold_m_s, kNoiseBandSigmas * vel_walk);
  // The detectors normalise their statistics by these sigmas.
  p.detector.sigma_acc_m_s2 = std::max(p.detector.sigma_acc_m_s2, sa);
  p.detector.sigma_gyro_rad_s = std::max(p.detector.sigma_gyro_rad_s, sg);
  return p;
}

}  // namespace sins::dr
