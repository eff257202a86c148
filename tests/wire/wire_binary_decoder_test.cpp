#include <gtest/gtest.h>

#include <random>

#include "io/wire/binary_decoder.hpp"
#include "wire/wire_test_stream.hpp"

namespace sins::wire {
namespace {

using test::Frame;

std::vector<Event> decodeChunked(const std::vector<std::uint8_t>& bytes, std::size_t min_chunk,
                                 std::size_t max_chunk, std::uint32_t seed,
                                 DecoderCounters* counters = nullptr) {
  BinaryDecoder decoder;
  std::vector<Event> events;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> chunk(min_chunk, max_chunk);
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t n = std::min(chunk(rng), bytes.size() - pos);
    decoder.feed(bytes.data() + pos, n, events);
    pos += n;
  }
  if (counters)
    *counters = decoder.counters();
  return events;
}

// Checks that `events` are exactly the frames, in order, with SI values from the datasheet.
void expectExactly(const std::vector<Frame>& frames, const std::vector<Event>& events) {
  ASSERT_EQ(events.size(), frames.size());
  const double t0_s = 0xFFFFFFFFu * 1e-6;  // the stream's first stamp is near the wrap
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    const Event& e = events[k];
    if (f.type == SINS_WIRE_TYPE_IMU16 || f.type == SINS_WIRE_TYPE_IMU32) {
      const auto* imu = std::get_if<ImuEvent>(&e);
      ASSERT_NE(imu, nullptr) << k;
      EXPECT_EQ(imu->t_us, f.imu.t_us);
      EXPECT_EQ(imu->burst.wide32, f.type == SINS_WIRE_TYPE_IMU32);
      EXPECT_EQ(imu->burst.diag_stat, f.imu.diag_stat);
      EXPECT_EQ(imu->burst.temp_out, f.imu.temp_out);
      EXPECT_EQ(imu->burst.data_cntr, f.imu.data_cntr);
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(imu->burst.gyro[i], f.imu.gyro[i]) << k;
        ASSERT_EQ(imu->burst.accel[i], f.imu.accel[i]) << k;
      }
      const double lsb_deg = imu->burst.wide32 ? 1.0 / 655360.0 : 0.1;
      EXPECT_DOUBLE_EQ(imu->sample.gyro_body_rad_s.x(), f.imu.gyro[0] * lsb_deg * kDegToRad);
      const double lsb_g = imu->burst.wide32 ? 1.0 / 52428800.0 : 1.25e-3;
      EXPECT_NEAR(imu->sample.acc_body_m_s2.z(), f.imu.accel[2] * lsb_g * kStandardGravity_m_s2,
                  1e-12 * std::abs(f.imu.accel[2] * lsb_g * kStandardGravity_m_s2));
      EXPECT_EQ(imu->lost_before, 0u);
      // Unwrapped: always after the first stamp, never a 71-minute jump back.
      EXPECT_GE(imu->sample.t_s, t0_s - 0.03);
      EXPECT_LT(imu->sample.t_s, t0_s + 1e4);
    } else if (f.type == SINS_WIRE_TYPE_MAG) {
      const auto* mag = std::get_if<MagEvent>(&e);
      ASSERT_NE(mag, nullptr) << k;
      EXPECT_EQ(mag->t_us, f.mag.t_us);
      EXPECT_EQ(mag->counts.x, f.mag.counts[0]);
      EXPECT_EQ(mag->counts.y, f.mag.counts[1]);
      EXPECT_EQ(mag->counts.z, f.mag.counts[2]);
      EXPECT_EQ(mag->counts.cycle_count, f.mag.cycle_count);
      const double gain = *rm3100::gainLsbPerMicroTesla(f.mag.cycle_count);
      EXPECT_DOUBLE_EQ(mag->sample.mag_sensor_uT.y(), f.mag.counts[1] / gain);
    } else if (f.type == SINS_WIRE_TYPE_DEVICE_INFO) {
      const auto* info = std::get_if<DeviceInfoEvent>(&e);
      ASSERT_NE(info, nullptr) << k;
      EXPECT_EQ(info->info.imu_prod_id, 0x4056);
      EXPECT_EQ(info->info.imu_rate_hz, 2000.0f);
      EXPECT_EQ(info->info.mag_cycle_count, 200);
    } else if (f.type == SINS_WIRE_TYPE_CALIBRATION) {
      const auto* cal = std::get_if<CalibrationEvent>(&e);
      ASSERT_NE(cal, nullptr) << k;
      EXPECT_EQ(cal->request_seq, static_cast<std::uint16_t>(k));
      EXPECT_EQ(cal->calibration.hard_iron_uT[0], 12.5f);
      EXPECT_EQ(cal->calibration.soft_iron[8], 1.0f);
    } else if (f.type == SINS_WIRE_TYPE_ACK) {
      const auto* ack = std::get_if<AckEvent>(&e);
      ASSERT_NE(ack, nullptr) << k;
      EXPECT_EQ(ack->ack.seq, static_cast<std::uint16_t>(k));
      EXPECT_EQ(ack->ack.cmd_type, SINS_WIRE_TYPE_SET_RATES);
    } else {
      const auto* cmd = std::get_if<CommandEvent>(&e);
      ASSERT_NE(cmd, nullptr) << k;
      EXPECT_EQ(cmd->type, f.type);
      EXPECT_EQ(cmd->seq, static_cast<std::uint16_t>(k));
      if (f.type == SINS_WIRE_TYPE_SET_RATES) {
        EXPECT_EQ(cmd->set_rates.imu_rate_hz, 200.0f);
        EXPECT_EQ(cmd->set_rates.mag_cycle_count, 200);
        EXPECT_EQ(cmd->set_rates.imu_wide32, 1);
      }
      if (f.type == SINS_WIRE_TYPE_UPLOAD_CALIBRATION) {
        EXPECT_EQ(cmd->calibration.soft_iron[1], -0.25f);
      }
    }
  }
}

class RoundTrip : public ::testing::TestWithParam<bool> {};

TEST_P(RoundTrip, AnyChunkingGivesExactlyTheFrames) {
  const bool wide32 = GetParam();
  const auto frames = test::makeFrames(20000, wide32, 7);
  const auto bytes = test::concat(frames);
  struct Chunking {
    std::size_t lo, hi;
  };
  for (const Chunking c : {Chunking{1, 1}, Chunking{1, 40}, Chunking{1, 65536},
                           Chunking{65536, 65536}, Chunking{bytes.size(), bytes.size()}}) {
    SCOPED_TRACE(::testing::Message() << "chunks " << c.lo << ".." << c.hi);
    DecoderCounters counters;
    const auto events = decodeChunked(bytes, c.lo, c.hi, 3, &counters);
    expectExactly(frames, events);
    EXPECT_EQ(counters.bytes, bytes.size());
    EXPECT_EQ(counters.frames, frames.size());
    EXPECT_EQ(counters.frame_bytes, bytes.size());
    EXPECT_EQ(counters.garbage_bytes, 0u);
    EXPECT_EQ(counters.resyncs, 0u);
    EXPECT_EQ(counters.crc_errors, 0u);
    EXPECT_EQ(counters.lost_samples, 0u);
    EXPECT_EQ(counters.unknown_types, 0u);
    std::size_t per_type[256] = {};
    for (const auto& f : frames)
      ++per_type[f.type];
    for (int t = 0; t < 256; ++t)
      EXPECT_EQ(counters.frames_by_type[t], per_type[t]) << t;
  }
}

INSTANTIATE_TEST_SUITE_P(BothWidths, RoundTrip, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Imu32" : "Imu16"; });

std::vector<std::uint8_t> imuFrame(std::uint32_t t_us, std::uint16_t cntr) {
  sins_wire_imu_t s{};
  s.t_us = t_us;
  s.data_cntr = cntr;
  s.accel[2] = 800;  // 1 g
  return test::encodeWith(sins_wire_encode_imu16, s);
}

TEST(BinaryDecoder, UnwrapsTimestampsAndFlagsLostAndDuplicatedSamples) {
  std::vector<std::uint8_t> bytes;
  const std::pair<std::uint32_t, std::uint16_t> stamps[] = {
      {0xFFFFFF00u, 65534}, {0xFFFFFFF0u, 65535}, {0x00000010u, 0},  // wrap of both
      {0x00000020u, 0},                                              // duplicate
      {0x00000050u, 4},                                              // 3 lost
  };
  for (const auto& [t, c] : stamps) {
    const auto f = imuFrame(t, c);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  ASSERT_EQ(events.size(), 4u);  // the duplicate is dropped by default
  const double t0 = 0xFFFFFF00u * 1e-6;
  EXPECT_NEAR(std::get<ImuEvent>(events[1]).sample.t_s - t0, 0xF0 * 1e-6, 1e-9);
  EXPECT_NEAR(std::get<ImuEvent>(events[2]).sample.t_s - t0, (0x100 + 0x10) * 1e-6, 1e-9);
  EXPECT_NEAR(std::get<ImuEvent>(events[3]).sample.t_s - t0, (0x100 + 0x50) * 1e-6, 1e-9);
  EXPECT_EQ(std::get<ImuEvent>(events[3]).lost_before, 3u);
  EXPECT_NEAR(std::get<ImuEvent>(events[0]).sample.acc_body_m_s2.z(), kStandardGravity_m_s2, 1e-12);
  EXPECT_EQ(decoder.counters().duplicate_samples, 1u);
  EXPECT_EQ(decoder.counters().lost_samples, 3u);
  EXPECT_EQ(decoder.counters().imu_samples, 4u);
}

TEST(BinaryDecoder, KeepsDuplicatesWhenAsked) {
  auto bytes = imuFrame(10, 5);
  const auto again = imuFrame(20, 5);
  bytes.insert(bytes.end(), again.begin(), again.end());
  BinaryDecoder decoder(BinaryDecoderParams{.drop_duplicate_imu = false});
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(std::get<ImuEvent>(events[1]).duplicate);
}

TEST(BinaryDecoder, RejectsBadCrcAndFindsTheNextFrame) {
  auto bad = imuFrame(10, 1);
  bad[10] ^= 0x01;
  const auto good = imuFrame(20, 2);
  std::vector<std::uint8_t> bytes = bad;
  bytes.insert(bytes.end(), good.begin(), good.end());
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(std::get<ImuEvent>(events[0]).t_us, 20u);
  EXPECT_EQ(decoder.counters().crc_errors, 1u);
  EXPECT_EQ(decoder.counters().garbage_bytes, bad.size());
  EXPECT_EQ(decoder.counters().resyncs, 1u);
}

TEST(BinaryDecoder, RejectsWrongLengthForKnownTypeWithoutWaitingForIt) {
  auto bad = imuFrame(10, 1);
  bad[4] = 200;  // claims 200 bytes of payload: a 16-bit IMU frame has 22
  const auto good = imuFrame(20, 2);
  std::vector<std::uint8_t> bytes = bad;
  bytes.insert(bytes.end(), good.begin(), good.end());
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(decoder.counters().bad_lengths, 1u);
  EXPECT_EQ(decoder.counters().crc_errors, 0u);
  EXPECT_EQ(decoder.pendingBytes(), 0u);
}

TEST(BinaryDecoder, SkipsValidFramesOfUnknownTypeAndCountsThem) {
  std::uint8_t frame[SINS_WIRE_MAX_FRAME];
  frame[SINS_WIRE_HEADER_SIZE] = 0x42;
  const std::size_t n = sins_wire_finish_frame(frame, 0x7E, 1);
  const auto good = imuFrame(20, 2);
  std::vector<std::uint8_t> bytes(frame, frame + n);
  bytes.insert(bytes.end(), good.begin(), good.end());
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(bytes.data(), bytes.size(), events);
  EXPECT_EQ(events.size(), 1u);
  EXPECT_EQ(decoder.counters().unknown_types, 1u);
  EXPECT_EQ(decoder.counters().frames_by_type[0x7E], 1u);
  EXPECT_EQ(decoder.counters().garbage_bytes, 0u);
}

TEST(BinaryDecoder, DropsMagFramesWithUnknownCycleCount) {
  sins_wire_mag_t m{};
  m.cycle_count = 123;
  std::uint8_t frame[SINS_WIRE_MAX_FRAME];
  const std::size_t n = sins_wire_encode_mag(frame, sizeof frame, &m);
  BinaryDecoder decoder;
  std::vector<Event> events;
  decoder.feed(frame, n, events);
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(decoder.counters().bad_cycle_counts, 1u);
}

TEST(Encoder, RefusesTooSmallBuffer) {
  sins_wire_imu_t s{};
  std::uint8_t frame[SINS_WIRE_MAX_FRAME];
  EXPECT_EQ(sins_wire_encode_imu16(frame, 31, &s), 0u);
  EXPECT_EQ(sins_wire_encode_imu16(frame, 32, &s), 32u);
  EXPECT_EQ(sins_wire_encode_imu32(frame, 44, &s), 44u);
  sins_wire_mag_t m{};
  EXPECT_EQ(sins_wire_encode_mag(frame, sizeof frame, &m), 25u);
}

TEST(Encoder, Int24RoundTripsTheFullRange) {
  std::uint8_t b[3];
  for (std::int32_t v : {-(1 << 23), -1, 0, 1, (1 << 23) - 1}) {
    sins_put_i24le(b, v);
    EXPECT_EQ(sins_get_i24le(b), v);
  }
}

}  // namespace
}  // namespace sins::wire
