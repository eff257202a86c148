#pragma once
// Loose-coupling gate with hold-off: a sensor is used only while its test passes, and after a
// failure only once the test has passed continuously for the hold-off time (so a disturbance
// has really gone before the gate reopens).
#include "core/ahrs/ahrs_output.hpp"

namespace sins::ahrs {

struct HoldOffGate {
  bool open = true;  ///< false after a rejection until the hold-off has passed
  bool inside_since_valid = false;
  double inside_since_s = 0.0;  ///< time the test started passing again

  /// inside: the sample passed its test; reason_outside: the decision reported when it did not.
  GateDecision evaluate(bool inside, GateDecision reason_outside, double t_s, double holdoff_s);
};

}  // namespace sins::ahrs
