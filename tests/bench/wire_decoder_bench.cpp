// Decoder throughput in MB/s (bytes fed per second): binary frames and Raw: text.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "io/wire/binary_decoder.hpp"
#include "io/wire/csv_text_decoder.hpp"
#include "io/wire/raw_text_decoder.hpp"

namespace {

using sins::wire::Event;

// 2000 Hz IMU + 100 Hz magnetometer mix, 1 MiB of frames.
std::vector<std::uint8_t> binaryStream(bool wide32) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> out;
  std::uint8_t frame[SINS_WIRE_MAX_FRAME];
  std::uint32_t t_us = 0;
  std::uint16_t cntr = 0;
  while (out.size() < (1u << 20)) {
    sins_wire_imu_t s{};
    s.t_us = t_us += 500;
    s.data_cntr = cntr++;
    for (int i = 0; i < 3; ++i) {
      s.gyro[i] = static_cast<std::int16_t>(rng());
      s.accel[i] = static_cast<std::int16_t>(rng());
    }
    const std::size_t n = wide32 ? sins_wire_encode_imu32(frame, sizeof frame, &s)
                                 : sins_wire_encode_imu16(frame, sizeof frame, &s);
    out.insert(out.end(), frame, frame + n);
    if (cntr % 20 == 0) {
      sins_wire_mag_t m{};
      m.t_us = t_us;
      m.counts[0] = static_cast<std::int32_t>(rng() % 100000);
      m.cycle_count = 200;
      const std::size_t k = sins_wire_encode_mag(frame, sizeof frame, &m);
      out.insert(out.end(), frame, frame + k);
    }
  }
  return out;
}

void decodeBinary(benchmark::State& state, bool wide32) {
  const auto bytes = binaryStream(wide32);
  const std::size_t chunk = static_cast<std::size_t>(state.range(0));
  sins::wire::BinaryDecoder decoder;
  std::vector<Event> events;
  events.reserve(1u << 16);
  for (auto _ : state) {
    for (std::size_t pos = 0; pos < bytes.size(); pos += chunk) {
      decoder.feed(bytes.data() + pos, std::min(chunk, bytes.size() - pos), events);
      benchmark::DoNotOptimize(events.data());
      events.clear();
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}

void BM_WireDecodeBinary16(benchmark::State& state) {
  decodeBinary(state, false);
}
void BM_WireDecodeBinary32(benchmark::State& state) {
  decodeBinary(state, true);
}
BENCHMARK(BM_WireDecodeBinary16)->Arg(4096)->Arg(65536)->Arg(7);
BENCHMARK(BM_WireDecodeBinary32)->Arg(4096);

// 1 MiB of MotionCal-style lines with realistic magnitudes.
std::string rawTextStream() {
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> small(-200, 200);
  std::string out;
  char line[128];
  while (out.size() < (1u << 20)) {
    std::snprintf(line, sizeof line, "Raw:%d,%d,%d,%d,%d,%d,%d,%d,%d\r\n", small(rng), small(rng),
                  8192 + small(rng), small(rng), small(rng), small(rng), 150 + small(rng),
                  -80 + small(rng), -400 + small(rng));
    out += line;
  }
  return out;
}

std::string csvTextStream() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::string out = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";
  char line[256];
  for (int k = 0; out.size() < (1u << 20); ++k) {
    std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.3f,%.3f,%.3f\n",
                  k * 0.005, u(rng), u(rng), u(rng), u(rng), u(rng), 9.8 + u(rng), 20 + u(rng),
                  u(rng), -40 + u(rng));
    out += line;
  }
  return out;
}

template <class Decoder>
void decodeText(benchmark::State& state, const std::string& text) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  std::vector<Event> events;
  events.reserve(1u << 16);
  Decoder decoder;
  for (auto _ : state) {
    for (std::size_t pos = 0; pos < text.size(); pos += 4096) {
      decoder.feed(bytes + pos, std::min<std::size_t>(4096, text.size() - pos), events);
      benchmark::DoNotOptimize(events.data());
      events.clear();
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_WireDecodeRawText(benchmark::State& state) {
  decodeText<sins::wire::RawTextDecoder>(state, rawTextStream());
}
void BM_WireDecodeCsvText(benchmark::State& state) {
  decodeText<sins::wire::CsvTextDecoder>(state, csvTextStream());
}
BENCHMARK(BM_WireDecodeRawText);
BENCHMARK(BM_WireDecodeCsvText);

}  // namespace
