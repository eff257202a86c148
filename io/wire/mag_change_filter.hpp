#pragma once
// Sample-and-hold magnetometers (e.g. the one in Fusion's example data: ~8 Hz repeated in a
// 100 Hz table) repeat the last value until a new one arrives; this keeps only the new ones.
#include <optional>

#include "core/types/samples.hpp"

namespace sins::wire {

/// Auto: on for Fusion-style CSV (known sample-and-hold), off for everything else.
enum class MagHoldMode { Auto, On, Off };

class MagChangeFilter {
 public:
  /// True if `m` differs from the last sample let through (always true for the first).
  bool isNew(const MagSample& m) {
    if (last_ && *last_ == m.mag_sensor_uT)
      return false;
    last_ = m.mag_sensor_uT;
    return true;
  }
  void reset() { last_.reset(); }

 private:
  std::optional<Eigen::Vector3d> last_;
};

}  // namespace sins::wire
