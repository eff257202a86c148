#pragma once
// Lost and duplicated IMU samples from the ADIS16470 DATA_CNTR register (+1 per sample, wraps
// at 65535 -> 0).
#include <cstdint>

namespace sins::wire {

class DataCounterTracker {
 public:
  struct Step {
    std::uint16_t lost = 0;  ///< samples missing before this one
    bool duplicate = false;  ///< same counter as the previous sample
    bool jump = false;       ///< counter went backwards: tracking restarted, nothing counted lost
  };

  Step update(std::uint16_t counter) {
    Step step;
    if (started_) {
      const auto diff = static_cast<std::uint16_t>(counter - last_);
      if (diff == 0)
        step.duplicate = true;
      else if (diff < 0x8000u)
        step.lost = static_cast<std::uint16_t>(diff - 1u);
      else
        step.jump = true;
    }
    started_ = true;
    last_ = counter;
    return step;
  }
  void reset() { *this = DataCounterTracker{}; }

 private:
  bool started_ = false;
  std::uint16_t last_ = 0;
};

}  // namespace sins::wire
