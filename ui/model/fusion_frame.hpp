#pragma once
// One fusion output sample as the UI sees it: plain values, copied across the thread boundary.
// The worker fills it from the AHRS (core/ahrs) and dead-reckoning (core/dr) outputs; the UI
// only plots it. Units are SI and named in every field.
#include <array>
#include <cstdint>
#include <vector>

#include <QMetaType>

namespace sins::ui {

/// Why a sensor's update was or was not used by the AHRS at one sample.
enum class GateState : std::uint8_t {
  kNotAvailable = 0,    ///< no sample of that sensor at this step
  kUsed,                ///< the update was applied
  kRejectedMagnitude,   ///< |a| too far from g, or |m| too far from the reference field
  kRejectedDip,         ///< magnetic dip angle outside the tolerance
  kRejectedInnovation,  ///< heading disagrees with the gyro-propagated heading
  kNoHeading,           ///< magnetometer valid, but the field is (nearly) vertical: no heading
  kRejectedRecovering,  ///< held off while recovering after a long rejection
  kSuspendedMotion,     ///< accelerometer: not used while the dead reckoning reports a push
};

/// Which rule of the zero-velocity detector fired (none when moving).
enum class ZuptRule : std::uint8_t {
  kNone = 0,
  kAccMagnitude,  ///< |a| close to g for long enough
  kGyroNorm,      ///< |omega| below the threshold
  kAccVariance,   ///< windowed acceleration variance below the threshold
  kCombined,      ///< several rules agreed
};

struct FusionFrame {
  double t_s = 0.0;  ///< sample time, seconds since the start of the session

  // Attitude (AHRS).
  std::array<double, 4> q_nav_body{1.0, 0.0, 0.0, 0.0};  ///< Hamilton, [w x y z], body -> nav
  std::array<double, 9> C_nav_body{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< row-major C_b^n
  double roll_rad = 0.0;                                        ///< Z-Y-X Euler angles
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  std::array<double, 3> gyro_bias_body_rad_s{0.0, 0.0, 0.0};
  GateState acc_gate = GateState::kNotAvailable;
  GateState mag_gate = GateState::kNotAvailable;

  // Navigation-frame kinematics (DR).
  std::array<double, 3> acc_nav_raw_m_s2{0.0, 0.0, 0.0};        ///< C_b^n a - g, before baseline
  std::array<double, 3> acc_nav_baseline_m_s2{0.0, 0.0, 0.0};   ///< baseline-shift estimate
  std::array<double, 3> acc_nav_corrected_m_s2{0.0, 0.0, 0.0};  ///< raw minus baseline
  std::array<double, 3> vel_nav_m_s{0.0, 0.0, 0.0};
  std::array<double, 3> pos_nav_m{0.0, 0.0, 0.0};
  bool zupt_active = false;
  ZuptRule zupt_rule = ZuptRule::kNone;

  // Vectors for the 3-D attitude view, in the navigation frame.
  std::array<double, 3> gravity_nav_m_s2{0.0, 0.0, -9.80665};
  std::array<double, 3> mag_nav_uT{0.0, 0.0, 0.0};  ///< measured field rotated to nav (0 if none)
};

using FusionBatch = std::vector<FusionFrame>;

/// Short words for a gate state, shown in the gate timeline and tooltips.
const char* gateStateText(GateState state);
const char* zuptRuleText(ZuptRule rule);

}  // namespace sins::ui

Q_DECLARE_METATYPE(sins::ui::FusionFrame)
Q_DECLARE_METATYPE(sins::ui::FusionBatch)
