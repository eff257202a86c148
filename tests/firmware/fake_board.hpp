#pragma once
// The firmware core on a fake board: a HAL whose SPI is served by the register-level sensor
// models (firmware/models), a microsecond clock advanced by the test, a UART that captures what
// the firmware sends and feeds it the host's commands, and a RAM "flash" for the calibration.
// Everything the firmware sends is decoded with the host's own decoder.
#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "io/wire/binary_decoder.hpp"
#include "sensor_board.h"
#include "sins_fw.h"

namespace sins::firmware::test {

/// Constant motion in 32-bit ADIS units and a constant field; tests change it freely.
struct Motion {
  std::array<std::int32_t, 3> gyro32{};
  std::array<std::int32_t, 3> accel32{0, 0, 52428800};  // 1 g on z
  std::array<float, 3> field_uT{20.0f, -5.0f, 40.0f};
};

class FakeBoard {
 public:
  FakeBoard() {
    sensor_feed_t feed{};
    feed.ctx = this;
    feed.imu = [](void* ctx, std::uint32_t, std::int32_t g[3], std::int32_t a[3], std::int16_t* t) {
      const auto* self = static_cast<FakeBoard*>(ctx);
      for (int i = 0; i < 3; ++i) {
        g[i] = self->motion.gyro32[i];
        a[i] = self->motion.accel32[i];
      }
      *t = 50;
    };
    feed.field = [](void* ctx, std::uint32_t, float f[3]) {
      const auto* self = static_cast<FakeBoard*>(ctx);
      for (int i = 0; i < 3; ++i)
        f[i] = self->motion.field_uT[i];
    };
    sensor_board_init(&board, &feed, now_us);
    hal.ctx = this;
    hal.spi_transfer = [](void* ctx, sins_fw_spi_device_t d, const std::uint8_t* tx,
                          std::uint8_t* rx, std::size_t n) {
      auto* self = static_cast<FakeBoard*>(ctx);
      ++self->spi_transactions[d];
      sensor_board_spi(&self->board, d, tx, rx, n);
    };
    hal.mag_drdy = [](void* ctx) {
      return sensor_board_mag_drdy(&static_cast<FakeBoard*>(ctx)->board);
    };
    hal.micros = [](void* ctx) { return static_cast<FakeBoard*>(ctx)->now_us; };
    hal.delay_us = [](void* ctx, std::uint32_t us) { static_cast<FakeBoard*>(ctx)->advance(us); };
    hal.uart_write = [](void* ctx, const std::uint8_t* data, std::size_t n) -> std::size_t {
      auto* self = static_cast<FakeBoard*>(ctx);
      const std::size_t take = std::min(n, self->uart_budget);
      self->uart_budget -= take;
      self->sent.insert(self->sent.end(), data, data + take);
      return take;
    };
    hal.uart_read = [](void* ctx, std::uint8_t* data, std::size_t cap) -> std::size_t {
      auto* self = static_cast<FakeBoard*>(ctx);
      std::size_t n = 0;
      while (n < cap && !self->to_device.empty()) {
        data[n++] = self->to_device.front();
        self->to_device.pop_front();
      }
      return n;
    };
    hal.store = [](void* ctx, const std::uint8_t* data, std::size_t n) {
      auto* self = static_cast<FakeBoard*>(ctx);
      ++self->store_calls;
      if (self->flash_broken)
        return -1;
      self->flash.assign(data, data + n);
      return 0;
    };
    hal.load = [](void* ctx, std::uint8_t* data, std::size_t n) {
      auto* self = static_cast<FakeBoard*>(ctx);
      if (self->flash.size() != n)
        return -1;
      std::copy(self->flash.begin(), self->flash.end(), data);
      return 0;
    };
  }

  /// Moves the clock; the sensors run their samples and DR edges reach the firmware.
  void advance(std::uint32_t us) {
    now_us += us;
    std::uint32_t edge_us = 0;
    if (sensor_board_advance(&board, now_us, &edge_us) > 0 && started)
      sins_fw_imu_data_ready(&fw, edge_us);
  }

  void start(const sins_fw_config_t* config = nullptr) {
    sins_fw_config_t defaults;
    sins_fw_default_config(&defaults);
    defaults.device_serial = 0x5155;
    sins_fw_init(&fw, &hal, config ? config : &defaults);
    started = true;
  }

  /// Runs the main loop for `us` microseconds, polling every `step_us`.
  void run(std::uint32_t us, std::uint32_t step_us = 50) {
    for (std::uint32_t t = 0; t < us; t += step_us) {
      advance(step_us);
      uart_budget = uart_capacity;
      sins_fw_poll(&fw);
    }
  }

  /// Decodes everything sent since the last call.
  std::vector<wire::Event> received() {
    std::vector<wire::Event> events;
    decoder.feed(sent.data(), sent.size(), events);
    sent.clear();
    return events;
  }

  void send(const std::uint8_t* frame, std::size_t n) {
    to_device.insert(to_device.end(), frame, frame + n);
  }

  template <typename T>
  static std::vector<T> only(const std::vector<wire::Event>& events) {
    std::vector<T> out;
    for (const auto& e : events)
      if (const auto* p = std::get_if<T>(&e))
        out.push_back(*p);
    return out;
  }

  Motion motion;
  sensor_board_t board{};
  sins_fw_hal_t hal{};
  sins_fw_t fw{};
  std::uint32_t now_us = 1000;
  bool started = false;
  std::size_t uart_capacity = 1u << 20;  ///< bytes the UART takes per poll
  std::size_t uart_budget = 1u << 20;
  std::vector<std::uint8_t> sent;
  std::deque<std::uint8_t> to_device;
  std::vector<std::uint8_t> flash;
  bool flash_broken = false;
  int store_calls = 0;
  std::array<std::uint32_t, 2> spi_transactions{};
  wire::BinaryDecoder decoder;
};

}  // namespace sins::firmware::test
