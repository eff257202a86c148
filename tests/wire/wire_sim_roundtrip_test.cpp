// Simulator -> encoder -> arbitrary chunking -> decoder gives exactly the simulator's samples.
#include <gtest/gtest.h>

#include <random>

#include "core/sim/simulator.hpp"
#include "io/wire/binary_decoder.hpp"
#include "io/wire/frame_writer.hpp"
#include "io/wire/sim_device_info.hpp"

namespace sins::wire {
namespace {

struct Case {
  const char* scenario;
  bool burst32;
  std::uint32_t clock_start_us;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scenario << (c.burst32 ? " 32-bit" : " 16-bit") << " clock start " << c.clock_start_us;
}

class SimRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(SimRoundTrip, DecoderGivesTheSimulatorsSamples) {
  const Case c = GetParam();
  sim::ScenarioConfig scenario = sim::scenarioDefaults(c.scenario);
  scenario.duration_s = 12.0;
  sim::DeviceConfig device;
  device.dec_rate = 0;  // 2000 Hz
  device.burst32 = c.burst32;
  device.mcu_clock_start_us = c.clock_start_us;
  device.data_cntr_start = 65000;  // DATA_CNTR wraps too
  device.mag.rate_hz = 400.0;
  sim::Simulator simulator(scenario, device, 42);
  ASSERT_TRUE(simulator.ok()) << simulator.error();

  std::vector<sim::Event> expected;
  std::vector<std::uint8_t> bytes;
  for (sim::Event ev; simulator.next(ev);) {
    if (ev.kind == sim::Event::Kind::Imu)
      appendImuFrame(bytes, ev.imu.raw.t_us, ev.imu.raw.burst);
    else
      appendMagFrame(bytes, ev.mag.raw.t_us, ev.mag.raw.counts);
    expected.push_back(ev);
  }
  ASSERT_GT(expected.size(), 24000u);

  BinaryDecoder decoder;
  std::vector<Event> events;
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::size_t> chunk(1, 65536);
  for (std::size_t pos = 0; pos < bytes.size();) {
    const std::size_t n = std::min(chunk(rng), bytes.size() - pos);
    decoder.feed(bytes.data() + pos, n, events);
    pos += n;
  }
  ASSERT_EQ(events.size(), expected.size());
  // The decoder's clock is the MCU's (unwrapped), the simulator's starts at its clock start.
  const double offset_s = c.clock_start_us * 1e-6;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const sim::Event& want = expected[i];
    if (want.kind == sim::Event::Kind::Imu) {
      const auto* got = std::get_if<ImuEvent>(&events[i]);
      ASSERT_NE(got, nullptr) << i;
      ASSERT_EQ(got->t_us, want.imu.raw.t_us);
      ASSERT_EQ(got->sample.gyro_body_rad_s, want.imu.si.gyro_body_rad_s) << i;
      ASSERT_EQ(got->sample.acc_body_m_s2, want.imu.si.acc_body_m_s2) << i;
      ASSERT_EQ(got->sample.temperature_c, want.imu.si.temperature_c);
      ASSERT_EQ(got->sample.data_counter, want.imu.si.data_counter);
      ASSERT_EQ(got->burst.diag_stat, want.imu.raw.burst.diag_stat);
      ASSERT_NEAR(got->sample.t_s - offset_s, want.imu.si.t_s, 1e-9) << i;
    } else {
      const auto* got = std::get_if<MagEvent>(&events[i]);
      ASSERT_NE(got, nullptr) << i;
      ASSERT_EQ(got->sample.mag_sensor_uT, want.mag.si.mag_sensor_uT) << i;
      ASSERT_EQ(got->counts.cycle_count, want.mag.raw.counts.cycle_count);
      ASSERT_NEAR(got->sample.t_s - offset_s, want.mag.si.t_s, 1e-9) << i;
    }
  }
  EXPECT_EQ(decoder.counters().lost_samples, 0u);
  EXPECT_EQ(decoder.counters().duplicate_samples, 0u);
  EXPECT_EQ(decoder.counters().garbage_bytes, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SimRoundTrip,
                         ::testing::Values(Case{"static", false, 0}, Case{"static", true, 0},
                                           Case{"chair-circle", false, 0xFFFFFFFFu - 3000000u},
                                           Case{"chair-circle", true, 0xFFFFFFFFu - 3000000u}),
                         [](const auto& info) {
                           std::string name = std::string(info.param.scenario) +
                                              (info.param.burst32 ? "_32" : "_16") +
                                              (info.param.clock_start_us ? "_wrap" : "");
                           for (auto& ch : name)
                             if (ch == '-')
                               ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace sins::wire

namespace sins::wire {
namespace {

TEST(SimDeviceInfo, DescribesTheSimulatedDeviceAndRoundTrips) {
  sim::DeviceConfig device;
  device.dec_rate = 9;
  device.burst32 = true;
  device.mag.cycle_count = 400;
  device.mag.rate_hz = 50;
  const sins_wire_device_info_t info = simDeviceInfo(device, 0, 1, 2);
  std::vector<std::uint8_t> bytes;
  appendFrame(bytes, [&](std::uint8_t* b, std::size_t cap) {
    return sins_wire_encode_device_info(b, cap, &info);
  });
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  ASSERT_EQ(events.size(), 1u);
  const auto& got = std::get<DeviceInfoEvent>(events[0]).info;
  EXPECT_EQ(got.imu_rate_hz, 200.0f);
  EXPECT_EQ(got.mag_rate_hz, 50.0f);
  EXPECT_EQ(got.flags & SINS_WIRE_INFO_FLAG_IMU32, SINS_WIRE_INFO_FLAG_IMU32);
  EXPECT_EQ(got.gyro_lsb_per_deg_s, 655360.0f);
  EXPECT_EQ(got.accel_lsb_per_g, 52428800.0f);
  EXPECT_EQ(got.mag_lsb_per_uT, 150.0f);
  EXPECT_EQ(got.mag_cycle_count, 400);
  EXPECT_EQ(got.imu_dec_rate, 9);
  EXPECT_EQ(got.imu_prod_id, 0x4056);
  EXPECT_EQ(got.fw_patch, 2);
}

}  // namespace
}  // namespace sins::wire
