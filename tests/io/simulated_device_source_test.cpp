#include "io/simdev/simulated_device_source.hpp"

#include <QElapsedTimer>

#include <random>

#include <gtest/gtest.h>

#include "io/source/stream_decoder.hpp"
#include "io_test_support.hpp"

namespace {

using namespace sins;
using namespace sins::io;
using sins::io::test::coreApp;
using sins::io::test::spinUntil;

SimulatedDeviceSettings shortStatic(bool wide32, double duration_s = 2.0) {
  SimulatedDeviceSettings s;
  s.scenario = sim::scenarioDefaults("static");
  s.scenario.duration_s = duration_s;
  s.device.burst32 = wide32;
  s.seed = 7;
  s.loop = false;
  return s;
}

QByteArray frame(std::size_t (*encode)(std::uint8_t*, std::size_t, std::uint16_t),
                 std::uint16_t seq) {
  std::uint8_t buf[SINS_WIRE_MAX_FRAME];
  const std::size_t n = encode(buf, sizeof buf, seq);
  return QByteArray(reinterpret_cast<const char*>(buf), static_cast<qsizetype>(n));
}

// Simulator -> firmware encoder -> random chunking -> host decoder gives the simulator's exact
// SI samples, for both word widths.
TEST(SimulatedDevice, WireBytesDecodeToTheSimulatorsExactSamples) {
  for (bool wide32 : {false, true}) {
    const SimulatedDeviceSettings settings = shortStatic(wide32);
    const sim::Recording truth = sim::simulate(settings.scenario, settings.device, settings.seed);
    ASSERT_TRUE(truth.ok) << truth.error;
    SimulatedDevice device(settings);
    ASSERT_TRUE(device.ok()) << device.error();
    QByteArray stream;
    EXPECT_FALSE(device.produceUntil(1e9, stream)) << "a non-looping scenario ends";
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> chunk(1, 700);
    StreamDecoder decoder;
    SampleBatch got;
    for (qsizetype pos = 0; pos < stream.size();) {
      const qsizetype n = std::min<qsizetype>(chunk(rng), stream.size() - pos);
      decoder.decode(stream.mid(pos, n), got);
      pos += n;
    }
    ASSERT_EQ(got.imu.size(), truth.imu.size()) << "wide32 " << wide32;
    ASSERT_EQ(got.mag.size(), truth.mag.size());
    for (std::size_t i = 0; i < truth.imu.size(); ++i) {
      EXPECT_EQ(got.imu[i].t_s, truth.imu[i].t_s);
      EXPECT_EQ(got.imu[i].gyro_body_rad_s, truth.imu[i].gyro_body_rad_s) << i;
      EXPECT_EQ(got.imu[i].acc_body_m_s2, truth.imu[i].acc_body_m_s2) << i;
      EXPECT_EQ(got.imu[i].data_counter, truth.imu[i].data_counter);
    }
    for (std::size_t i = 0; i < truth.mag.size(); ++i) {
      EXPECT_EQ(got.mag[i].t_s, truth.mag[i].t_s);
      EXPECT_EQ(got.mag[i].mag_sensor_uT, truth.mag[i].mag_sensor_uT) << i;
    }
    EXPECT_EQ(decoder.counters().crc_errors, 0u);
    EXPECT_EQ(decoder.counters().lost_samples, 0u);
    EXPECT_EQ(decoder.counters().garbage_bytes, 0u);
    EXPECT_EQ(device.imuFramesSent(), truth.imu.size());
  }
}

TEST(SimulatedDeviceSource, AsFastAsPossibleDeliversEverySampleWithContinuousDataCounter) {
  coreApp();
  SimulatedSourceSettings s;
  s.device = shortStatic(false);
  s.speed = 0.0;
  SimulatedDeviceSource source(s);
  std::vector<ImuSample> imu;
  std::size_t mag = 0;
  std::vector<sins_wire_device_info_t> infos;
  QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
    imu.insert(imu.end(), b.imu.begin(), b.imu.end());
    mag += b.mag.size();
    infos.insert(infos.end(), b.device_info.begin(), b.device_info.end());
  });
  const sim::Recording truth = sim::simulate(s.device.scenario, s.device.device, s.device.seed);
  source.start();
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Finished; }, 3000));
  // 2 s (both ends included) at the default 200 Hz IMU / 100 Hz magnetometer.
  EXPECT_EQ(truth.imu.size(), 401u);
  EXPECT_EQ(imu.size(), truth.imu.size());
  EXPECT_EQ(mag, truth.mag.size());
  for (std::size_t i = 1; i < imu.size(); ++i)
    ASSERT_EQ(static_cast<std::uint16_t>(imu[i - 1].data_counter + 1), imu[i].data_counter) << i;
  ASSERT_EQ(infos.size(), 1u) << "DEVICE_INFO at boot";
  EXPECT_EQ(infos[0].request_seq, 0u);
  EXPECT_FLOAT_EQ(infos[0].imu_rate_hz, 200.0f);
  EXPECT_EQ(infos[0].imu_prod_id, 0x4056);
  EXPECT_EQ(source.decoderCounters().crc_errors, 0u);
  EXPECT_EQ(source.decoderCounters().lost_samples, 0u);
}

TEST(SimulatedDeviceSource, RealTimePacingNeverRunsAheadOfTheWallClock) {
  coreApp();
  SimulatedSourceSettings s;
  s.device = shortStatic(false, 60.0);
  SimulatedDeviceSource source(s);
  std::size_t imu = 0;
  double last_t = 0;
  QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
    imu += b.imu.size();
    if (!b.imu.empty())
      last_t = b.imu.back().t_s;
  });
  QElapsedTimer wall;
  wall.start();
  source.start();
  spinUntil([&] { return wall.elapsed() >= 300; }, 1000);
  const double elapsed_s = wall.elapsed() * 1e-3;
  source.stop();
  EXPECT_LE(last_t, elapsed_s + 1e-3);
  EXPECT_LE(imu, static_cast<std::size_t>(elapsed_s * 200.0) + 1);
  EXPECT_GE(imu, 20u) << "nothing came in 300 ms";
}

TEST(SimulatedDeviceSource, AnswersRequestInfoAndSetRates) {
  coreApp();
  SimulatedSourceSettings s;
  s.device = shortStatic(false, 30.0);
  s.speed = 20.0;
  SimulatedDeviceSource source(s);
  std::vector<sins_wire_device_info_t> infos;
  std::vector<wire::AckEvent> acks;
  std::vector<ImuSample> imu;
  QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
    infos.insert(infos.end(), b.device_info.begin(), b.device_info.end());
    acks.insert(acks.end(), b.acks.begin(), b.acks.end());
    imu.insert(imu.end(), b.imu.begin(), b.imu.end());
  });
  source.start();
  ASSERT_TRUE(source.sendToDevice(frame(&sins_wire_encode_request_info, 42)));
  ASSERT_TRUE(spinUntil([&] { return infos.size() >= 2; }, 1000));
  EXPECT_EQ(infos[1].request_seq, 42u);

  // SET_RATES: 1 kHz IMU in 32-bit words, 200 Hz magnetometer.
  sins_wire_set_rates_t r{};
  r.seq = 43;
  r.imu_rate_hz = 1000.0f;
  r.mag_rate_hz = 200.0f;
  r.mag_cycle_count = 200;
  r.imu_wide32 = 1;
  std::uint8_t buf[SINS_WIRE_MAX_FRAME];
  QByteArray set(reinterpret_cast<const char*>(buf),
                 static_cast<qsizetype>(sins_wire_encode_set_rates(buf, sizeof buf, &r)));
  ASSERT_TRUE(source.sendToDevice(set));
  ASSERT_TRUE(spinUntil([&] { return !acks.empty(); }, 1000));
  EXPECT_EQ(acks[0].ack.seq, 43u);
  EXPECT_EQ(acks[0].ack.status, SINS_WIRE_STATUS_OK);
  const std::size_t from = imu.size();
  ASSERT_TRUE(spinUntil([&] { return imu.size() > from + 50; }, 2000));
  EXPECT_NEAR(imu.back().t_s - imu[imu.size() - 2].t_s, 1e-3, 1e-9) << "1 kHz after SET_RATES";
  EXPECT_EQ(source.decoderCounters().lost_samples, 0u) << "DATA_CNTR continues across the change";
  EXPECT_TRUE(source.device()->deviceInfo().flags & SINS_WIRE_INFO_FLAG_IMU32);
  EXPECT_EQ(source.device()->deviceConfig().dec_rate, 1);

  // An impossible rate is refused.
  r.seq = 44;
  r.mag_cycle_count = 123;
  set = QByteArray(reinterpret_cast<const char*>(buf),
                   static_cast<qsizetype>(sins_wire_encode_set_rates(buf, sizeof buf, &r)));
  ASSERT_TRUE(source.sendToDevice(set));
  ASSERT_TRUE(spinUntil([&] { return acks.size() >= 2; }, 1000));
  EXPECT_EQ(acks[1].ack.seq, 44u);
  EXPECT_EQ(acks[1].ack.status, SINS_WIRE_STATUS_BAD_ARGUMENT);
}

TEST(SimulatedDeviceSource, BadScenarioIsAnErrorWithTheSimulatorsReason) {
  coreApp();
  SimulatedSourceSettings s;
  s.device.scenario.name = "no-such-scenario";
  SimulatedDeviceSource source(s);
  source.start();
  EXPECT_EQ(source.state(), SourceState::Error);
  EXPECT_FALSE(source.stateReason().isEmpty());
}

}  // namespace
