#include "ui/model/fusion_frame.hpp"

namespace sins::ui {

const char* gateStateText(GateState state) {
  switch (state) {
    case GateState::kNotAvailable:
      return "no sample";
    case GateState::kUsed:
      return "used";
    case GateState::kRejectedMagnitude:
      return "rejected: magnitude";
    case GateState::kRejectedDip:
      return "rejected: dip angle";
    case GateState::kRejectedInnovation:
      return "rejected: heading disagrees with the gyro";
    case GateState::kNoHeading:
      return "unused: field nearly vertical";
    case GateState::kRejectedRecovering:
      return "held off: recovering";
    case GateState::kSuspendedMotion:
      return "suspended: pushed";
  }
  return "unknown";
}

const char* zuptRuleText(ZuptRule rule) {
  switch (rule) {
    case ZuptRule::kNone:
      return "moving";
    case ZuptRule::kAccMagnitude:
      return "|a| = g";
    case ZuptRule::kGyroNorm:
      return "|omega| small";
    case ZuptRule::kAccVariance:
      return "low acc variance";
    case ZuptRule::kCombined:
      return "combined";
  }
  return "unknown";
}

}  // namespace sins::ui
