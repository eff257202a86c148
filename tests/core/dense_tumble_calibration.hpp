#pragma once
// The magnetometer calibration the AHRS and pipeline truth tests fly with: fitted on a denser
// tumble than the scenario's default (20 poses leave 35 % of the sphere empty, which the
// acceptance rule rejects); 100 poses with short stops cover it evenly.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/calib/mag_calibration.hpp"
#include "core/sim/simulator.hpp"

namespace sins::test {

inline sim::ScenarioConfig denseTumbleScenario() {
  auto s = sim::scenarioDefaults("calibration-tumble");
  s.poses = 100;
  s.tumble_stop_s = 0.1;
  s.duration_s = 120;
  return s;
}

struct DenseTumbleFit {
  sim::Recording recording;  ///< the tumble (its truth holds the device's hard iron)
  calib::MagCalibrationResult fit;
};

/// Simulates the dense tumble on `device` with `seed` and fits it (expects both to succeed).
inline DenseTumbleFit fitDenseTumble(const sim::DeviceConfig& device, std::uint64_t seed) {
  DenseTumbleFit r{sim::simulate(denseTumbleScenario(), device, seed), {}};
  EXPECT_TRUE(r.recording.ok) << r.recording.error;
  std::vector<Eigen::Vector3d> points;
  for (const auto& m : r.recording.mag)
    points.push_back(m.mag_sensor_uT);
  r.fit = calib::calibrateMagnetometer(points);
  EXPECT_TRUE(r.fit.ok) << r.fit.error;
  return r;
}

}  // namespace sins::test
