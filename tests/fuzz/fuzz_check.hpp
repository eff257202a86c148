#pragma once
// Invariant checks for the fuzz targets: a broken invariant prints what broke and aborts, which
// libFuzzer reports as a crash with the input that caused it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <variant>
#include <vector>

#include "io/wire/events.hpp"

#define SINS_FUZZ_CHECK(cond)                                                                 \
  do {                                                                                        \
    if (!(cond)) {                                                                            \
      std::fprintf(stderr, "fuzz invariant broken: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (0)

namespace sins::fuzz {

struct EventTally {
  std::uint64_t imu = 0;
  std::uint64_t mag = 0;
};

/// Every decoded sample is finite (a NaN must never leave a decoder); returns the event counts.
inline EventTally checkEvents(const std::vector<wire::Event>& events) {
  EventTally tally;
  for (const wire::Event& e : events) {
    if (const auto* imu = std::get_if<wire::ImuEvent>(&e)) {
      SINS_FUZZ_CHECK(std::isfinite(imu->sample.t_s));
      SINS_FUZZ_CHECK(imu->sample.gyro_body_rad_s.allFinite());
      SINS_FUZZ_CHECK(imu->sample.acc_body_m_s2.allFinite());
      ++tally.imu;
    } else if (const auto* mag = std::get_if<wire::MagEvent>(&e)) {
      SINS_FUZZ_CHECK(std::isfinite(mag->sample.t_s));
      SINS_FUZZ_CHECK(mag->sample.mag_sensor_uT.allFinite());
      ++tally.mag;
    }
  }
  return tally;
}

/// The counters agree with what was fed and with the events emitted.
inline void checkCounters(const wire::DecoderCounters& c, std::uint64_t fed, EventTally tally) {
  SINS_FUZZ_CHECK(c.bytes == fed);
  SINS_FUZZ_CHECK(c.imu_samples == tally.imu);
  SINS_FUZZ_CHECK(c.mag_samples == tally.mag);
  SINS_FUZZ_CHECK(c.frame_bytes <= c.bytes);
  SINS_FUZZ_CHECK(c.garbage_bytes <= c.bytes);
}

}  // namespace sins::fuzz
