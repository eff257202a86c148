#include "io/simdev/simulated_device.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace sins::io {

namespace {
template <typename Encode>
void appendFrame(QByteArray& out, Encode&& encode) {
  std::uint8_t buf[SINS_WIRE_MAX_FRAME];
  const std::size_t n = encode(buf, sizeof buf);
  out.append(reinterpret_cast<const char*>(buf), static_cast<qsizetype>(n));
}
}  // namespace

SimulatedDevice::SimulatedDevice(SimulatedDeviceSettings settings)
    : settings_(std::move(settings)) {
  clock_origin_us_ = settings_.device.mcu_clock_start_us;
  startSimulator(0.0);
}

SimulatedDevice::~SimulatedDevice() = default;

bool SimulatedDevice::startSimulator(double offset_s) {
  // A (re)start continues the MCU clock and DATA_CNTR, as firmware changing rates would.
  sim::DeviceConfig device = settings_.device;
  const auto offset_us = static_cast<std::int64_t>(std::llround(offset_s * 1e6));
  device.mcu_clock_start_us = clock_origin_us_ + static_cast<std::uint32_t>(offset_us);
  if (offset_s > 0.0)
    device.data_cntr_start = static_cast<std::uint16_t>(last_data_cntr_ + 1u);
  auto next = std::make_unique<sim::Simulator>(settings_.scenario, device, settings_.seed);
  if (!next->ok()) {
    error_ = "simulated device: " + next->error();
    return false;
  }
  sim_ = std::move(next);
  offset_s_ = static_cast<double>(offset_us) * 1e-6;
  has_pending_ = false;
  ended_ = false;
  return true;
}

bool SimulatedDevice::produceUntil(double t_s, QByteArray& out) {
  if (!sim_ || !ok())
    return false;
  for (;;) {
    if (!has_pending_) {
      if (ended_ || !sim_->next(pending_)) {
        ended_ = true;
        if (!settings_.loop)
          return false;
        // Next power-on-relative start: one IMU period after the last sample.
        const double period_s = settings_.device.imuPeriodUs() * 1e-6;
        if (!startSimulator(last_time_s_ + period_s))
          return false;
        continue;
      }
      has_pending_ = true;
    }
    const double t_rel =
        pending_.kind == sim::Event::Kind::Imu ? pending_.imu.si.t_s : pending_.mag.si.t_s;
    const double t_dev = offset_s_ + t_rel;
    if (t_dev > t_s)
      return true;
    encode(pending_, out);
    last_time_s_ = t_dev;
    has_pending_ = false;
  }
}

void SimulatedDevice::encode(const sim::Event& e, QByteArray& out) {
  if (e.kind == sim::Event::Kind::Imu) {
    const auto& raw = e.imu.raw;
    sins_wire_imu_t w{};
    w.t_us = raw.t_us;
    w.diag_stat = raw.burst.diag_stat;
    for (int i = 0; i < 3; ++i) {
      w.gyro[i] = raw.burst.gyro[i];
      w.accel[i] = raw.burst.accel[i];
    }
    w.temp_out = raw.burst.temp_out;
    w.data_cntr = raw.burst.data_cntr;
    last_data_cntr_ = w.data_cntr;
    const bool wide = raw.burst.wide32;
    appendFrame(out, [&](std::uint8_t* b, std::size_t cap) {
      return wide ? sins_wire_encode_imu32(b, cap, &w) : sins_wire_encode_imu16(b, cap, &w);
    });
    ++imu_frames_;
  } else {
    const auto& raw = e.mag.raw;
    sins_wire_mag_t w{};
    w.t_us = raw.t_us;
    w.counts[0] = raw.counts.x;
    w.counts[1] = raw.counts.y;
    w.counts[2] = raw.counts.z;
    w.cycle_count = raw.counts.cycle_count;
    appendFrame(out,
                [&](std::uint8_t* b, std::size_t cap) { return sins_wire_encode_mag(b, cap, &w); });
    ++mag_frames_;
  }
}

sins_wire_device_info_t SimulatedDevice::deviceInfo(std::uint16_t request_seq) const {
  const sim::DeviceConfig& d = settings_.device;
  sins_wire_device_info_t info{};
  info.request_seq = request_seq;
  info.fw_major = 1;
  info.fw_minor = 0;
  info.fw_patch = 0;
  info.flags = static_cast<std::uint8_t>((d.burst32 ? SINS_WIRE_INFO_FLAG_IMU32 : 0u) |
                                         (calibration_ ? SINS_WIRE_INFO_FLAG_CALIBRATED : 0u));
  info.imu_prod_id = 0x4056;
  info.mag_revid = 0x22;
  info.device_serial = settings_.device_serial;
  info.imu_rate_hz = static_cast<float>(d.imuRateHz());
  info.mag_rate_hz = static_cast<float>(d.mag.rate_hz);
  info.gyro_range_deg_s = static_cast<float>(d.gyro.range_deg_s);
  info.accel_range_g = static_cast<float>(d.accel.range_g);
  info.gyro_lsb_per_deg_s = static_cast<float>(d.burst32 ? adis16470::kGyroLsbPerDegPerSec32
                                                         : 1.0 / adis16470::kGyroDegPerSecPerLsb16);
  info.accel_lsb_per_g =
      static_cast<float>(d.burst32 ? adis16470::kAccelLsbPerG32 : 1.0 / adis16470::kAccelGPerLsb16);
  info.mag_lsb_per_uT =
      static_cast<float>(rm3100::gainLsbPerMicroTesla(d.mag.cycle_count).value_or(0.0));
  info.mag_cycle_count = d.mag.cycle_count;
  info.imu_dec_rate = d.dec_rate;
  return info;
}

QByteArray SimulatedDevice::deviceInfoFrame(std::uint16_t request_seq) const {
  const sins_wire_device_info_t info = deviceInfo(request_seq);
  QByteArray out;
  appendFrame(out, [&](std::uint8_t* b, std::size_t cap) {
    return sins_wire_encode_device_info(b, cap, &info);
  });
  return out;
}

void SimulatedDevice::receiveFromHost(const QByteArray& bytes, QByteArray& out) {
  std::vector<wire::Event> events;
  host_decoder_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                     static_cast<std::size_t>(bytes.size()), events);
  for (const auto& e : events) {
    if (const auto* cmd = std::get_if<wire::CommandEvent>(&e))
      handle(*cmd, out);
  }
}

void SimulatedDevice::ack(std::uint16_t seq, std::uint8_t type, std::uint8_t status,
                          QByteArray& out) {
  sins_wire_ack_t a{};
  a.seq = seq;
  a.cmd_type = type;
  a.status = status;
  appendFrame(out,
              [&](std::uint8_t* b, std::size_t cap) { return sins_wire_encode_ack(b, cap, &a); });
}

void SimulatedDevice::handle(const wire::CommandEvent& cmd, QByteArray& out) {
  ++commands_;
  switch (cmd.type) {
    case SINS_WIRE_TYPE_REQUEST_INFO:
      out.append(deviceInfoFrame(cmd.seq));
      return;
    case SINS_WIRE_TYPE_UPLOAD_CALIBRATION:
      calibration_ = cmd.calibration;
      ack(cmd.seq, cmd.type, SINS_WIRE_STATUS_OK, out);
      return;
    case SINS_WIRE_TYPE_READ_CALIBRATION: {
      sins_wire_calibration_t c{};
      if (calibration_) {
        c = *calibration_;
      } else {
        c.soft_iron[0] = c.soft_iron[4] = c.soft_iron[8] = 1.0f;
      }
      const std::uint16_t status = calibration_ ? SINS_WIRE_CAL_VALID : SINS_WIRE_CAL_NONE;
      appendFrame(out, [&](std::uint8_t* b, std::size_t cap) {
        return sins_wire_encode_calibration(b, cap, cmd.seq, status, &c);
      });
      return;
    }
    case SINS_WIRE_TYPE_SET_RATES: {
      const sins_wire_set_rates_t& r = cmd.set_rates;
      sim::DeviceConfig next = settings_.device;
      if (!(r.imu_rate_hz > 0.0f) || !(r.mag_rate_hz > 0.0f) ||
          !rm3100::gainLsbPerMicroTesla(r.mag_cycle_count) ||
          r.mag_rate_hz > sim::maxMagRateHz(r.mag_cycle_count)) {
        ack(cmd.seq, cmd.type, SINS_WIRE_STATUS_BAD_ARGUMENT, out);
        return;
      }
      // ODR = 2000 / (DEC_RATE + 1): the nearest supported rate (DEVICE_INFO reports it).
      const long dec = std::lround(adis16470::kInternalSampleRate_Hz / r.imu_rate_hz) - 1;
      next.dec_rate = static_cast<std::uint16_t>(std::clamp(dec, 0L, 1999L));
      next.mag.cycle_count = r.mag_cycle_count;
      next.mag.rate_hz = r.mag_rate_hz;
      next.burst32 = r.imu_wide32 != 0;
      if (!sim::validate(next).empty()) {
        ack(cmd.seq, cmd.type, SINS_WIRE_STATUS_BAD_ARGUMENT, out);
        return;
      }
      const sim::DeviceConfig previous = settings_.device;
      settings_.device = next;
      const double restart_s = last_time_s_ + previous.imuPeriodUs() * 1e-6;
      if (!startSimulator(restart_s)) {
        settings_.device = previous;
        error_.clear();
        startSimulator(restart_s);
        ack(cmd.seq, cmd.type, SINS_WIRE_STATUS_BAD_ARGUMENT, out);
        return;
      }
      ack(cmd.seq, cmd.type, SINS_WIRE_STATUS_OK, out);
      return;
    }
    default:
      ack(cmd.seq, cmd.type, SINS_WIRE_STATUS_UNSUPPORTED, out);
      return;
  }
}

}  // namespace sins::io
