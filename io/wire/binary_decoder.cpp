#include "io/wire/binary_decoder.hpp"

#include <algorithm>
#include <cstring>

#include "io/wire/crc_table.hpp"

namespace sins::wire {

namespace {
constexpr std::size_t kMaxFrame = SINS_WIRE_MAX_FRAME;
// The carry buffer holds a partial frame (< kMaxFrame) plus up to kMaxFrame new bytes.
constexpr std::size_t kBufferSize = 2 * kMaxFrame;
}  // namespace

BinaryDecoder::BinaryDecoder(BinaryDecoderParams params) : params_(params), buf_(kBufferSize) {}

void BinaryDecoder::reset() {
  counters_ = DecoderCounters{};
  clock_.reset();
  data_counter_.reset();
  in_sync_ = true;
  used_ = 0;
}

void BinaryDecoder::feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out) {
  counters_.bytes += n;
  while (n > 0) {
    if (used_ == 0) {
      // Fast path: decode straight from the caller's bytes, keep only the unfinished tail.
      const std::size_t consumed = parse(data, n, out);
      std::memcpy(buf_.data(), data + consumed, n - consumed);
      used_ = n - consumed;
      return;
    }
    // A frame is split across feeds: append enough to finish it, then go back to the fast path.
    const std::size_t take = std::min(n, kMaxFrame);
    std::memcpy(buf_.data() + used_, data, take);
    const std::size_t total = used_ + take;
    const std::size_t consumed = parse(buf_.data(), total, out);
    if (consumed >= used_) {
      // The carried bytes are done; whatever was not consumed is still in the caller's buffer.
      const std::size_t from_input = consumed - used_;
      data += from_input;
      n -= from_input;
      used_ = 0;
    } else {
      std::memmove(buf_.data(), buf_.data() + consumed, total - consumed);
      used_ = total - consumed;
      data += take;
      n -= take;
    }
  }
}

void BinaryDecoder::discard(std::size_t n) {
  counters_.garbage_bytes += n;
  if (in_sync_) {
    ++counters_.resyncs;
    in_sync_ = false;
  }
}

std::size_t BinaryDecoder::parse(const std::uint8_t* p, std::size_t n, std::vector<Event>& out) {
  std::size_t i = 0;
  while (n - i >= SINS_WIRE_HEADER_SIZE) {
    const std::uint8_t* f = p + i;
    if (f[0] != SINS_WIRE_SYNC0) {
      const void* next = std::memchr(f + 1, SINS_WIRE_SYNC0, n - i - 1);
      const std::size_t skip =
          next ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(next) - f) : n - i;
      discard(skip);
      i += skip;
      continue;
    }
    if (f[1] != SINS_WIRE_SYNC1) {
      discard(1);
      ++i;
      continue;
    }
    if (f[2] != SINS_WIRE_VERSION) {
      ++counters_.bad_versions;
      discard(1);
      ++i;
      continue;
    }
    const std::uint8_t type = f[3];
    const std::size_t len = sins_get_u16le(f + 4);
    const int expected = sins_wire_payload_length(type);
    if (len > SINS_WIRE_MAX_PAYLOAD ||
        (expected >= 0 && len != static_cast<std::size_t>(expected))) {
      ++counters_.bad_lengths;
      discard(1);
      ++i;
      continue;
    }
    const std::size_t size = SINS_WIRE_OVERHEAD + len;
    if (n - i < size)
      break;  // wait for the rest of the frame
    const std::uint32_t crc = crc32(f, SINS_WIRE_HEADER_SIZE + len);
    if (crc != sins_get_u32le(f + SINS_WIRE_HEADER_SIZE + len)) {
      ++counters_.crc_errors;
      discard(1);
      ++i;
      continue;
    }
    accept(f, type, len, out);
    counters_.frame_bytes += size;
    in_sync_ = true;
    i += size;
  }
  // Tail shorter than a header: drop bytes that cannot start a frame right away.
  while (i < n && n - i < SINS_WIRE_HEADER_SIZE) {
    const std::uint8_t* f = p + i;
    const std::size_t left = n - i;
    const bool could_start = f[0] == SINS_WIRE_SYNC0 && (left < 2 || f[1] == SINS_WIRE_SYNC1) &&
                             (left < 3 || f[2] == SINS_WIRE_VERSION);
    if (could_start)
      break;
    if (left >= 3 && f[0] == SINS_WIRE_SYNC0 && f[1] == SINS_WIRE_SYNC1)
      ++counters_.bad_versions;
    discard(1);
    ++i;
  }
  return i;
}

void BinaryDecoder::accept(const std::uint8_t* frame, std::uint8_t type, std::size_t len,
                           std::vector<Event>& out) {
  ++counters_.frames;
  ++counters_.frames_by_type[type];
  const std::uint8_t* payload = frame + SINS_WIRE_HEADER_SIZE;
  switch (type) {
    case SINS_WIRE_TYPE_IMU16:
      acceptImu(payload, false, out);
      break;
    case SINS_WIRE_TYPE_IMU32:
      acceptImu(payload, true, out);
      break;
    case SINS_WIRE_TYPE_MAG:
      acceptMag(payload, out);
      break;
    case SINS_WIRE_TYPE_DEVICE_INFO: {
      DeviceInfoEvent e;
      sins_wire_parse_device_info(payload, &e.info);
      out.emplace_back(e);
      break;
    }
    case SINS_WIRE_TYPE_CALIBRATION: {
      CalibrationEvent e;
      e.request_seq = sins_get_u16le(payload);
      e.status = sins_get_u16le(payload + 2);
      sins_wire_parse_calibration_body(payload, &e.calibration);
      out.emplace_back(e);
      break;
    }
    case SINS_WIRE_TYPE_ACK: {
      AckEvent e;
      sins_wire_parse_ack(payload, &e.ack);
      out.emplace_back(e);
      break;
    }
    case SINS_WIRE_TYPE_REQUEST_INFO:
    case SINS_WIRE_TYPE_READ_CALIBRATION:
    case SINS_WIRE_TYPE_SET_RATES:
    case SINS_WIRE_TYPE_UPLOAD_CALIBRATION: {
      CommandEvent e;
      e.type = type;
      e.seq = sins_get_u16le(payload);
      if (type == SINS_WIRE_TYPE_SET_RATES)
        sins_wire_parse_set_rates(payload, &e.set_rates);
      if (type == SINS_WIRE_TYPE_UPLOAD_CALIBRATION)
        sins_wire_parse_calibration_body(payload, &e.calibration);
      out.emplace_back(e);
      break;
    }
    default:
      (void)len;
      ++counters_.unknown_types;
      break;
  }
}

void BinaryDecoder::acceptImu(const std::uint8_t* payload, bool wide32, std::vector<Event>& out) {
  sins_wire_imu_t w;
  if (wide32)
    sins_wire_parse_imu32(payload, &w);
  else
    sins_wire_parse_imu16(payload, &w);
  const DataCounterTracker::Step step = data_counter_.update(w.data_cntr);
  counters_.lost_samples += step.lost;
  counters_.counter_jumps += step.jump ? 1u : 0u;
  const double t_s = clock_.toSeconds(w.t_us);
  if (step.duplicate) {
    ++counters_.duplicate_samples;
    if (params_.drop_duplicate_imu)
      return;
  }
  ImuEvent e;
  e.t_us = w.t_us;
  e.burst.wide32 = wide32;
  e.burst.diag_stat = w.diag_stat;
  for (int k = 0; k < 3; ++k) {
    e.burst.gyro[k] = w.gyro[k];
    e.burst.accel[k] = w.accel[k];
  }
  e.burst.temp_out = w.temp_out;
  e.burst.data_cntr = w.data_cntr;
  e.sample = adis16470::toSi(e.burst, t_s);
  e.lost_before = step.lost;
  e.duplicate = step.duplicate;
  ++counters_.imu_samples;
  out.emplace_back(e);
}

void BinaryDecoder::acceptMag(const std::uint8_t* payload, std::vector<Event>& out) {
  sins_wire_mag_t w;
  sins_wire_parse_mag(payload, &w);
  const double t_s = clock_.toSeconds(w.t_us);
  const auto gain = rm3100::gainLsbPerMicroTesla(w.cycle_count);
  if (!gain) {
    ++counters_.bad_cycle_counts;  // no datasheet gain: converting would be a silent guess
    return;
  }
  MagEvent e;
  e.t_us = w.t_us;
  e.counts = {w.counts[0], w.counts[1], w.counts[2], w.cycle_count};
  e.sample.t_s = t_s;
  e.sample.mag_sensor_uT = Eigen::Vector3d(w.counts[0], w.counts[1], w.counts[2]) / *gain;
  ++counters_.mag_samples;
  out.emplace_back(e);
}

}  // namespace sins::wire
