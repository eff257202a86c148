#pragma once
// Shared by the GUI tests (header only: every .cpp in tests/ui is its own executable).
// Synthetic fusion frames with known values, settings isolation and optional screenshots.
#include <QDir>
#include <QStandardPaths>
#include <QWidget>
#include <QtGlobal>

#include <array>
#include <cmath>

#include "ui/model/fusion_frame.hpp"

namespace sins::ui::test {

/// Keeps QSettings of the tests away from the user's.
inline void isolateSettings() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("SINS Studio Tests"));
  QCoreApplication::setApplicationName(QStringLiteral("sins-gui-tests"));
}

/// Saves `widget` as NAME.png into $SINS_SCREENSHOT_DIR when that variable is set.
inline void screenshot(QWidget* widget, const QString& name) {
  const QString dir = qEnvironmentVariable("SINS_SCREENSHOT_DIR");
  if (dir.isEmpty())
    return;
  QDir().mkpath(dir);
  widget->grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

/// A board turning about a tilted axis at 20 °/s, walking a circle of 2 m radius, standing still
/// (ZUPT) for 0.5 s of every 2 s, with the magnetometer gate rejecting 0.3 s of every 3 s.
inline FusionFrame syntheticFrame(double t) {
  FusionFrame f;
  f.t_s = t;
  const double angle = 20.0 * 3.14159265358979 / 180.0 * t;
  const std::array<double, 3> axis{0.2672612419, 0.5345224838, 0.8017837257};  // (1,2,3)/|.|
  const double s = std::sin(angle / 2.0);
  f.q_nav_body = {std::cos(angle / 2.0), axis[0] * s, axis[1] * s, axis[2] * s};
  const double w = f.q_nav_body[0], x = f.q_nav_body[1], y = f.q_nav_body[2], z = f.q_nav_body[3];
  f.C_nav_body = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                  2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  f.roll_rad = std::atan2(f.C_nav_body[7], f.C_nav_body[8]);
  f.pitch_rad = -std::asin(std::clamp(f.C_nav_body[6], -1.0, 1.0));
  f.yaw_rad = std::atan2(f.C_nav_body[3], f.C_nav_body[0]);
  const double phase = std::fmod(t, 2.0);
  f.zupt_active = phase > 1.5;
  f.zupt_rule = f.zupt_active ? ZuptRule::kCombined : ZuptRule::kNone;
  const double omega = 0.25;  // rad/s around the circle
  f.pos_nav_m = {2.0 * std::cos(omega * t) - 2.0, 2.0 * std::sin(omega * t), 0.02 * std::sin(t)};
  f.vel_nav_m_s = f.zupt_active ? std::array<double, 3>{0, 0, 0}
                                : std::array<double, 3>{-0.5 * std::sin(omega * t),
                                                        0.5 * std::cos(omega * t), 0.0};
  f.acc_nav_baseline_m_s2 = {0.02 + 0.01 * std::sin(0.1 * t), -0.015, 0.03};
  f.acc_nav_corrected_m_s2 = {0.6 * std::sin(3.0 * t), 0.4 * std::cos(2.0 * t),
                              0.1 * std::sin(7.0 * t)};
  for (int i = 0; i < 3; ++i)
    f.acc_nav_raw_m_s2[std::size_t(i)] =
        f.acc_nav_corrected_m_s2[std::size_t(i)] + f.acc_nav_baseline_m_s2[std::size_t(i)];
  const double mag_phase = std::fmod(t, 3.0);
  f.mag_gate = mag_phase > 2.7 ? GateState::kRejectedMagnitude
                               : (mag_phase > 2.5 ? GateState::kRejectedDip : GateState::kUsed);
  f.acc_gate =
      f.zupt_active || std::fmod(t, 5.0) < 4.0 ? GateState::kUsed : GateState::kRejectedMagnitude;
  f.gravity_nav_m_s2 = {0.0, 0.0, -9.80665};
  f.mag_nav_uT = {0.0, 20.0, -43.0};
  return f;
}

inline FusionBatch syntheticBatch(double t0, int count, double rate_hz) {
  FusionBatch batch;
  batch.reserve(std::size_t(count));
  for (int i = 0; i < count; ++i)
    batch.push_back(syntheticFrame(t0 + i / rate_hz));
  return batch;
}

}  // namespace sins::ui::test
