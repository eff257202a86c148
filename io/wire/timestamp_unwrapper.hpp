#pragma once
// Unwraps the MCU's uint32 microsecond time stamp (wraps every 71.6 min) into seconds.
#include <cstdint>

namespace sins::wire {

/// Each stamp is taken relative to the previous one as a signed 32-bit step, so wrap-arounds and
/// small steps backwards (IMU and magnetometer frames interleaved slightly out of order) are both
/// right; a gap longer than 2^31 µs (35.8 min) between two frames cannot be told from a step back.
class TimestampUnwrapper {
 public:
  /// Seconds on the MCU clock; the first stamp maps to t_us * 1e-6 (no offset removed).
  double toSeconds(std::uint32_t t_us) {
    if (!started_) {
      started_ = true;
      unwrapped_us_ = t_us;
    } else {
      unwrapped_us_ += static_cast<std::int32_t>(t_us - last_us_);
    }
    last_us_ = t_us;
    return static_cast<double>(unwrapped_us_) * 1e-6;
  }
  void reset() { *this = TimestampUnwrapper{}; }

 private:
  bool started_ = false;
  std::uint32_t last_us_ = 0;
  std::int64_t unwrapped_us_ = 0;
};

}  // namespace sins::wire
