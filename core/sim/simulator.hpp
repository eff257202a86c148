#pragma once
// The simulator: a scenario's analytic truth sampled by a simulated ADIS16470 and RM3100, each on
// its own clock, stamped by the MCU's uint32 microsecond clock. Deterministic from the seed.
//
// Streaming: Simulator::next() yields events in time order without holding the run in memory
// (1-hour 2 kHz runs, live simulated device). Batch: simulate() collects a whole Recording.
//
// SI views are exactly the raw device words converted with core/device scale factors
// (adis16470::toSi, counts / rm3100 gain), so an io decoder gives the same numbers. Their time
// t_s is the MCU timestamp relative to the clock start, unwrapped: (t_us - mcu_clock_start_us)
// in seconds; the truth is evaluated at exactly that instant (sample times are whole µs).
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/device/adis16470.hpp"
#include "core/device/rm3100.hpp"
#include "core/sim/device_config.hpp"
#include "core/sim/motion.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/sensor_errors.hpp"
#include "core/sim/truth.hpp"
#include "core/types/samples.hpp"

namespace sins::sim {

/// What the MCU sends for one IMU sample.
struct RawImuSample {
  std::uint32_t t_us = 0;  ///< MCU clock, µs, wraps at 2^32
  adis16470::Burst burst;
};

/// What the MCU sends for one magnetometer sample.
struct RawMagSample {
  std::uint32_t t_us = 0;
  rm3100::Counts counts;
};

/// Magnetometer counts to µT with the datasheet gain of their cycle count (NaN if unknown).
Eigen::Vector3d magCountsToMicroTesla(const rm3100::Counts& counts);

struct ImuEvent {
  RawImuSample raw;
  ImuSample si;
  TruthSample truth;
};

struct MagEvent {
  RawMagSample raw;
  MagSample si;
  TruthSample truth;
  Eigen::Vector3d field_body_uT = Eigen::Vector3d::Zero();    ///< true field in body axes
                                                              ///< (Earth + disturbance)
  Eigen::Vector3d field_sensor_uT = Eigen::Vector3d::Zero();  ///< noiseless sensor output
                                                              ///< (after hard/soft iron)
  bool disturbed = false;                                     ///< a disturbance episode is active
};

struct Event {
  enum class Kind { Imu, Mag };
  Kind kind = Kind::Imu;
  ImuEvent imu;  ///< valid when kind == Imu
  MagEvent mag;  ///< valid when kind == Mag
};

/// Errors actually used in a run (drawn from the seed or taken from the config).
struct RealisedErrors {
  TriadRealisation gyro;   ///< turn_on_bias rad/s, scale_cross dimensionless
  TriadRealisation accel;  ///< turn_on_bias m/s^2
  MagRealisation mag;
  Eigen::Vector3d field_world_uT = Eigen::Vector3d::Zero();  ///< Earth field (ENU)
};

class Simulator {
 public:
  Simulator(const ScenarioConfig& scenario, const DeviceConfig& device, std::uint64_t seed);

  /// False if the configuration was rejected; error() says why and next() yields nothing.
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  /// Next event in time order (IMU first on equal times). False at the end of the scenario.
  bool next(Event& out);

  const RealisedErrors& errors() const { return errors_; }
  const ScenarioConfig& scenario() const { return scenario_; }
  const DeviceConfig& device() const { return device_; }
  double durationS() const { return scenario_.duration_s; }
  /// Truth at any time (same motion the sensors see).
  TruthSample truthAt(double t_s) const;
  /// True field in body axes at a truth state (Earth field + active disturbances).
  Eigen::Vector3d fieldBodyAt(const TruthSample& truth, bool* disturbed = nullptr) const;

 private:
  std::int64_t imuTimeUs(std::uint64_t n) const;
  std::int64_t magTimeUs(std::uint64_t n) const;
  void makeImuEvent(std::int64_t t_rel_us, ImuEvent& ev);
  void makeMagEvent(std::int64_t t_rel_us, MagEvent& ev);

  ScenarioConfig scenario_;
  DeviceConfig device_;
  std::string error_;
  std::unique_ptr<Motion> motion_;
  RealisedErrors errors_;
  std::mt19937_64 imu_rng_;
  std::mt19937_64 mag_rng_;
  std::unique_ptr<TriadErrorModel> gyro_;
  std::unique_ptr<TriadErrorModel> accel_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::int64_t end_us_ = 0;
  std::uint64_t imu_n_ = 0;
  std::uint64_t mag_n_ = 0;
};

/// A whole run in memory: truth[i] belongs to imu[i] / imu_raw[i].
struct Recording {
  bool ok = false;
  std::string error;
  std::vector<ImuSample> imu;
  std::vector<RawImuSample> imu_raw;
  std::vector<TruthSample> truth;
  std::vector<MagSample> mag;
  std::vector<RawMagSample> mag_raw;
  std::vector<Eigen::Vector3d> mag_field_body_uT;  ///< true body field per mag sample
  std::vector<TruthSample> mag_truth;              ///< truth per mag sample
  RealisedErrors errors;
};

Recording simulate(const ScenarioConfig& scenario, const DeviceConfig& device, std::uint64_t seed);

}  // namespace sins::sim
