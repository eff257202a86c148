#pragma once
// Noise-dependent dead-reckoning thresholds from the sensor's measured noise. The profiles' bands
// ("acceleration unchanged within 0.02 m/s^2", the detectors' sigmas) are set for the ADIS16470
// (~0.014 m/s^2 per sample at 200 Hz); a noisier accelerometer never stays inside them, so a still
// sensor would never be recognised as still. Each band is raised to what this sensor's noise needs
// (never lowered: the profile's value stays the floor).
#include "core/dr/dead_reckoning_params.hpp"

namespace sins::dr {

/// White noise of one sample, as measured at rest (e.g. the AHRS alignment window).
struct MeasuredImuNoise {
  double acc_sigma_m_s2 = 0.0;     ///< per-axis standard deviation (largest axis), m/s^2
  double gyro_sigma_rad_s = 0.0;   ///< per-axis standard deviation (largest axis), rad/s
  double sample_interval_s = 0.0;  ///< mean IMU sample interval, s
};

/// How far outside its noise a still sensor's statistic may wander: bands are this many standard
/// deviations of the quantity they test (a 2-D Gaussian exceeds 4.5 sigma with p = 4e-5).
inline constexpr double kNoiseBandSigmas = 4.5;

/// params with every noise-dependent band raised to kNoiseBandSigmas of the measured noise;
/// unchanged if the noise is unknown (zero or not finite).
DeadReckoningParams withMeasuredNoise(const DeadReckoningParams& params,
                                      const MeasuredImuNoise& noise);

}  // namespace sins::dr
