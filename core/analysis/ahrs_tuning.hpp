#pragma once
// Applying a measured noise tuning (characterize's key = value file) to the AHRS parameters.
//
// What is set (both modes' fields; every other parameter keeps its default):
//  * seed: seed_gyro_noise_floor_rad_s / seed_acc_noise_floor_m_s2 = the capture's per-sample AC
//    RMS (the article's R0 = Q0, RMS over the axes; valid at the capture's sample rate, which the
//    file records). The seed filter still takes R0 = Q0 from its own 2 s alignment window when
//    that is larger; the tuning is a floor from a long, quiet record.
//  * mekf: gyro_noise_density_rad_s_rthz and rest_gyro_noise_density_rad_s_rthz = max(default,
//    N) with N the gyro angle random walk (mekfPredict adds N^2 dt to the attitude variance, the
//    rest pseudo-measurement uses N^2 / dt per sample); gyro_bias_random_walk_rad_s2_rthz =
//    max(default, the tuning's bias walk: K when measured, else B / sqrt(tau_B)).
//    Only raised, never lowered: the MEKF defaults are allowances for scale-factor,
//    misalignment and motion errors, 10-40x above an ADIS16470's white noise. Lowering them to
//    the measured noise was tried on the simulator and made the attitude worse (chair-circle
//    mekf RMS 0.73 -> 1.83 deg with N as the gyro density; 0.73 -> 0.98 deg with N only as the
//    rest density; docs/characterisation.md), so a static capture can only tell the filter that
//    a unit is noisier than the allowance.
// The accelerometer-direction and magnetometer-heading noises are model error (motion,
// disturbances): a static capture says nothing about them.
#include <string>
#include <vector>

#include "core/ahrs/ahrs_params.hpp"
#include "core/analysis/noise_tuning.hpp"

namespace sins::analysis {

/// One parameter the tuning changed (for the fuse summary and the GUI).
struct AppliedSetting {
  std::string name;  ///< AhrsParams field name
  std::string unit;
  double before = 0.0;
  double after = 0.0;
};

/// Smallest bias random walk the tuning sets, rad/s/sqrt(s).
inline constexpr double kMinBiasWalk_rad_s_sqrt_s = 1e-6;

/// Sets the noise fields listed above in `params` (both modes' fields, whatever params.mode is)
/// and returns what changed (only the fields it changed). Non-positive or non-finite figures
/// leave their field unchanged.
std::vector<AppliedSetting> applyNoiseTuning(const NoiseTuning& tuning, ahrs::AhrsParams& params);

}  // namespace sins::analysis
