#pragma once
// Magnetic disturbance model (after dlaidig/vqf): the field's norm and dip angle are compared with
// a reference that follows slow changes; a disturbance (a magnet, steel, a motor) changes them.
//  - undisturbed: norm and dip within tolerance of the reference for mag_min_undisturbed_s; the
//    reference then adapts with time constant mag_ref_tau_s (a calibration's slow norm ripple,
//    a building's gradient);
//  - a new field: a field that differs from the reference but stays consistent (norm and dip)
//    for mag_new_field_s of rotation (>= mag_new_field_min_rate_rad_s: only rotation shows that a
//    body-fixed offset, e.g. a magnet on the case, is absent) becomes the new reference;
//  - bounded rejection: after mag_max_rejection_s of rejection in one stretch the magnetometer is
//    used again with its variance multiplied by mag_rejection_factor, so the heading
//    never drifts without bound; the budget refills at that factor's rate while undisturbed.
#include "core/ahrs/ahrs_output.hpp"
#include "core/ahrs/ahrs_params.hpp"

namespace sins::ahrs {

struct MagDisturbanceState {
  double ref_norm_uT = 0.0;  ///< 0: no reference yet
  double ref_dip_rad = 0.0;
  bool have_current = false;
  double current_norm_uT = 0.0;  ///< low-passed (mag_current_tau_s)
  double current_dip_rad = 0.0;
  bool disturbed = false;
  double undisturbed_s = 0.0;  ///< time inside the tolerance without a break
  double candidate_norm_uT = 0.0;
  double candidate_dip_rad = 0.0;
  double candidate_s = 0.0;  ///< rotation time the candidate field has stayed consistent
  double rejected_s = 0.0;   ///< rejection budget used (see the file comment)
};

/// What the model says about one magnetometer sample.
struct MagDisturbanceDecision {
  /// kUsed, kRejectedNorm, kRejectedDip, kRejectedInnovation or kHoldOff.
  GateDecision gate = GateDecision::kUsed;
  bool new_reference = false;        ///< the reference was replaced at this sample
  bool after_max_rejection = false;  ///< used with inflated variance (bounded rejection)
};

class MagDisturbance {
 public:
  /// Starts with the reference measured at the alignment (norm_uT = 0: none).
  void reset(double norm_uT, double dip_rad);
  /// norm and dip of the sample (dip: angle between up and the field), whether its heading agrees
  /// with the gyro (true when not tested), dt since the previous sample, bias-free body rate (for
  /// the new-field test).
  MagDisturbanceDecision update(const AhrsParams& p, double norm_uT, double dip_rad,
                                bool heading_consistent, double dt_s, double rate_rad_s);
  const MagDisturbanceState& state() const { return s_; }

 private:
  MagDisturbanceState s_;
};

}  // namespace sins::ahrs
