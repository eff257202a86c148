// 10^6 frames through random corruption: every intact frame must come out exactly, nothing else
// may come out, and the counters that can be exact are exact.
#include <gtest/gtest.h>

#include <random>

#include "io/wire/binary_decoder.hpp"

namespace sins::wire {
namespace {

constexpr std::uint32_t kBaseUs = 0xF0000000u;  // wraps during the run
constexpr std::uint32_t kStepUs = 500;

std::uint64_t mix(std::uint64_t x) {  // splitmix64: frame content from its index
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

bool isMag(std::uint32_t k) {
  return k % 8 == 7;
}
std::uint32_t imuIndex(std::uint32_t k) {
  return k - k / 8;
}  // IMU frames before frame k

sins_wire_imu_t imuOf(std::uint32_t k) {
  sins_wire_imu_t s{};
  const std::uint64_t h = mix(k);
  s.t_us = kBaseUs + kStepUs * k;
  s.diag_stat = static_cast<std::uint16_t>(h & 0xFE);
  for (int i = 0; i < 3; ++i) {
    s.gyro[i] = static_cast<std::int16_t>(h >> (8 * i));
    s.accel[i] = static_cast<std::int16_t>(h >> (8 * i + 24));
  }
  s.temp_out = static_cast<std::int16_t>(h >> 48);
  s.data_cntr = static_cast<std::uint16_t>(imuIndex(k));
  return s;
}

sins_wire_mag_t magOf(std::uint32_t k) {
  sins_wire_mag_t m{};
  const std::uint64_t h = mix(k);
  m.t_us = kBaseUs + kStepUs * k;
  for (int i = 0; i < 3; ++i)
    m.counts[i] = rm3100::signExtend24(static_cast<std::uint32_t>(h >> (20 * i)));
  m.cycle_count = 200;
  return m;
}

std::size_t encodeFrame(std::uint32_t k, std::uint8_t* buf) {
  if (isMag(k)) {
    const auto m = magOf(k);
    return sins_wire_encode_mag(buf, SINS_WIRE_MAX_FRAME, &m);
  }
  const auto s = imuOf(k);
  return sins_wire_encode_imu16(buf, SINS_WIRE_MAX_FRAME, &s);
}

struct Damage {
  double byte_flip_p = 0;  ///< each byte of a frame replaced by another value
  double drop_p = 0;       ///< per frame: one random byte removed
  double insert_p = 0;     ///< per gap between frames: 1..16 random bytes inserted
};

struct Stream {
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint32_t> intact;  // indices of the frames that survived untouched
  std::uint64_t intact_bytes = 0;
  std::uint64_t bad_runs = 0;  // maximal runs of damaged material between intact frames
};

Stream makeStream(std::uint32_t frames, const Damage& d, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> nonzero(1, 255);
  Stream s;
  s.bytes.reserve(std::size_t{frames} * 40);
  bool prev_bad = false;
  auto markBad = [&] {
    if (!prev_bad)
      ++s.bad_runs;
    prev_bad = true;
  };
  std::geometric_distribution<long> flip_gap(d.byte_flip_p > 0 ? d.byte_flip_p : 0.5);
  long until_flip = flip_gap(rng);
  std::uint8_t frame[SINS_WIRE_MAX_FRAME];
  for (std::uint32_t k = 0; k < frames; ++k) {
    if (d.insert_p > 0 && u(rng) < d.insert_p) {
      const int n = 1 + static_cast<int>(rng() % 16);
      for (int i = 0; i < n; ++i)
        s.bytes.push_back(static_cast<std::uint8_t>(rng()));
      markBad();
    }
    std::size_t n = encodeFrame(k, frame);
    bool bad = false;
    // The last frame is always intact, so nothing damaged waits at the end of the stream.
    const bool last = k + 1 == frames;
    if (!last && d.byte_flip_p > 0) {
      // Independent per-byte damage, drawn as geometric gaps between damaged bytes.
      for (std::size_t i = 0; i < n; ++i) {
        if (until_flip-- == 0) {
          frame[i] ^= static_cast<std::uint8_t>(nonzero(rng));
          bad = true;
          until_flip = flip_gap(rng);
        }
      }
    }
    if (!last && d.drop_p > 0 && u(rng) < d.drop_p) {
      // Not from the CRC: dropping its last byte may just borrow the next frame's sync byte
      // and give back the same, correct frame (then the next one is the damaged one).
      // Dropping a byte equal to the one before it is the same as dropping that one (e.g. a
      // frame's sync byte after a CRC ending in 0xA5 damages the frame before): not modelled.
      const std::size_t at = rng() % (n - SINS_WIRE_CRC_SIZE);
      const int before = at > 0 ? frame[at - 1] : (s.bytes.empty() ? -1 : s.bytes.back());
      if (before != frame[at]) {
        std::copy(frame + at + 1, frame + n, frame + at);
        --n;
        bad = true;
      }
    }
    s.bytes.insert(s.bytes.end(), frame, frame + n);
    if (bad) {
      markBad();
    } else {
      s.intact.push_back(k);
      s.intact_bytes += n;
      prev_bad = false;
    }
  }
  return s;
}

void checkDecode(const Stream& s) {
  BinaryDecoder decoder;
  std::vector<Event> events;
  std::size_t next = 0;  // index into s.intact of the next expected frame
  std::uint64_t expected_lost = 0;
  std::int64_t prev_imu = -1;
  auto check = [&](const Event& ev) {
    ASSERT_LT(next, s.intact.size()) << "more frames accepted than were intact";
    const std::uint32_t k = s.intact[next++];
    if (isMag(k)) {
      const auto* e = std::get_if<MagEvent>(&ev);
      ASSERT_NE(e, nullptr) << "frame " << k;
      const auto m = magOf(k);
      ASSERT_EQ(e->t_us, m.t_us) << "frame " << k;
      ASSERT_EQ(e->counts.x, m.counts[0]);
      ASSERT_EQ(e->counts.y, m.counts[1]);
      ASSERT_EQ(e->counts.z, m.counts[2]);
      return;
    }
    const auto* e = std::get_if<ImuEvent>(&ev);
    ASSERT_NE(e, nullptr) << "frame " << k;
    const auto x = imuOf(k);
    ASSERT_EQ(e->t_us, x.t_us) << "frame " << k;
    ASSERT_EQ(e->burst.data_cntr, x.data_cntr);
    ASSERT_EQ(e->burst.diag_stat, x.diag_stat);
    ASSERT_EQ(e->burst.temp_out, x.temp_out);
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(e->burst.gyro[a], x.gyro[a]);
      ASSERT_EQ(e->burst.accel[a], x.accel[a]);
    }
    const std::int64_t idx = imuIndex(k);
    const std::int64_t lost = prev_imu >= 0 ? idx - prev_imu - 1 : 0;
    expected_lost += static_cast<std::uint64_t>(lost);
    ASSERT_EQ(e->lost_before, lost);
    prev_imu = idx;
    // Unwrapped time grows monotonically through the uint32 wrap.
    ASSERT_NEAR(e->sample.t_s, (kBaseUs + std::uint64_t{kStepUs} * k) * 1e-6, 1e-9);
  };
  // One 1 MiB feed, then odd-sized ones, so both decoder paths see damaged data.
  std::size_t pos = 0;
  while (pos < s.bytes.size()) {
    const std::size_t n = std::min<std::size_t>(pos == 0 ? (1u << 20) : 4093, s.bytes.size() - pos);
    decoder.feed(s.bytes.data() + pos, n, events);
    pos += n;
    for (const Event& ev : events) {
      check(ev);
      if (::testing::Test::HasFatalFailure())
        return;
    }
    events.clear();
  }
  const DecoderCounters& c = decoder.counters();
  EXPECT_EQ(next, s.intact.size()) << "intact frames lost";
  EXPECT_EQ(c.bytes, s.bytes.size());
  EXPECT_EQ(c.frames, s.intact.size());
  EXPECT_EQ(c.frame_bytes, s.intact_bytes);
  EXPECT_EQ(decoder.pendingBytes(), 0u);
  EXPECT_EQ(c.garbage_bytes, s.bytes.size() - s.intact_bytes);
  EXPECT_EQ(c.resyncs, s.bad_runs);
  EXPECT_EQ(c.lost_samples, expected_lost);
  EXPECT_EQ(c.duplicate_samples, 0u);
  EXPECT_EQ(c.counter_jumps, 0u);
}

constexpr std::uint32_t kFrames = 1000000;

TEST(WireCorruption, OnePercentByteCorruption) {
  const Stream s = makeStream(kFrames, Damage{.byte_flip_p = 0.01}, 11);
  ASSERT_GT(s.bad_runs, 100000u);  // the damage really happened (~27 % of frames)
  checkDecode(s);
}

TEST(WireCorruption, TenPercentByteCorruption) {
  const Stream s = makeStream(kFrames, Damage{.byte_flip_p = 0.10}, 12);
  ASSERT_GT(s.intact.size(), 20000u);  // ~3 % of frames survive; still 10^6 frames tried
  checkDecode(s);
}

TEST(WireCorruption, DroppedBytes) {
  const Stream s = makeStream(kFrames, Damage{.drop_p = 0.05}, 13);
  ASSERT_GT(s.bad_runs, 30000u);
  checkDecode(s);
}

TEST(WireCorruption, InsertedGarbage) {
  const Stream s = makeStream(kFrames, Damage{.insert_p = 0.05}, 14);
  ASSERT_GT(s.bad_runs, 40000u);
  ASSERT_EQ(s.intact.size(), kFrames);  // garbage between frames damages none of them
  checkDecode(s);
}

TEST(WireCorruption, EverythingAtOnce) {
  const Stream s =
      makeStream(kFrames, Damage{.byte_flip_p = 0.01, .drop_p = 0.02, .insert_p = 0.02}, 15);
  checkDecode(s);
}

}  // namespace
}  // namespace sins::wire
