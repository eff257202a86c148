#include "core/ahrs/gate.hpp"

namespace sins::ahrs {

GateDecision HoldOffGate::evaluate(bool inside, GateDecision reason_outside, double t_s,
                                   double holdoff_s) {
  if (!inside) {
    open = false;
    inside_since_valid = false;
    return reason_outside;
  }
  if (open)
    return GateDecision::kUsed;
  if (!inside_since_valid) {
    inside_since_valid = true;
    inside_since_s = t_s;
  }
  if (t_s - inside_since_s >= holdoff_s) {
    open = true;
    return GateDecision::kUsed;
  }
  return GateDecision::kHoldOff;
}

}  // namespace sins::ahrs
