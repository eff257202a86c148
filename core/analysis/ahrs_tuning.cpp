#include "core/analysis/ahrs_tuning.hpp"

#include <algorithm>
#include <cmath>

namespace sins::analysis {
namespace {

void set(std::vector<AppliedSetting>& applied, const char* name, const char* unit, double& field,
         double value) {
  if (!std::isfinite(value) || !(value > 0.0))
    return;
  applied.push_back({name, unit, field, value});
  field = value;
}

}  // namespace

std::vector<AppliedSetting> applyNoiseTuning(const NoiseTuning& tuning, ahrs::AhrsParams& params) {
  std::vector<AppliedSetting> applied;
  const double arw = tuning.gyro_arw_rad_sqrt_s;
  // The MEKF noises are only ever raised (see the header: the defaults are model-error
  // allowances; lowering them to the sensor's own noise made the attitude worse).
  if (arw > params.gyro_noise_density_rad_s_rthz)
    set(applied, "gyro_noise_density_rad_s_rthz", "rad/s/sqrt(Hz)",
        params.gyro_noise_density_rad_s_rthz, arw);
  if (arw > params.rest_gyro_noise_density_rad_s_rthz)
    set(applied, "rest_gyro_noise_density_rad_s_rthz", "rad/s/sqrt(Hz)",
        params.rest_gyro_noise_density_rad_s_rthz, arw);
  const double walk = std::max(tuning.gyro_bias_walk_rad_s_sqrt_s, kMinBiasWalk_rad_s_sqrt_s);
  if (std::isfinite(walk) && walk > params.gyro_bias_random_walk_rad_s2_rthz)
    set(applied, "gyro_bias_random_walk_rad_s2_rthz", "rad/s^2/sqrt(Hz)",
        params.gyro_bias_random_walk_rad_s2_rthz, walk);
  const double gyro_rms = std::sqrt(tuning.gyro_variance_rad2_s2.sum() / 3.0);
  const double acc_rms = std::sqrt(tuning.acc_variance_m2_s4.sum() / 3.0);
  set(applied, "seed_gyro_noise_floor_rad_s", "rad/s", params.seed_gyro_noise_floor_rad_s,
      gyro_rms);
  set(applied, "seed_acc_noise_floor_m_s2", "m/s^2", params.seed_acc_noise_floor_m_s2, acc_rms);
  return applied;
}

}  // namespace sins::analysis
