#include "core/ahrs/mag_disturbance.hpp"

#include <algorithm>
#include <cmath>

namespace sins::ahrs {

void MagDisturbance::reset(double norm_uT, double dip_rad) {
  s_ = MagDisturbanceState{};
  s_.ref_norm_uT = norm_uT;
  s_.ref_dip_rad = dip_rad;
  s_.candidate_norm_uT = norm_uT;
  s_.candidate_dip_rad = dip_rad;
  s_.disturbed = !(norm_uT > 0.0);
}

MagDisturbanceDecision MagDisturbance::update(const AhrsParams& p, double norm_uT, double dip_rad,
                                              bool heading_consistent, double dt,
                                              double rate_rad_s) {
  MagDisturbanceDecision d;
  if (!s_.have_current) {
    s_.have_current = true;
    s_.current_norm_uT = norm_uT;
    s_.current_dip_rad = dip_rad;
  } else {
    const double alpha = p.mag_current_tau_s > 0.0 ? dt / (p.mag_current_tau_s + dt) : 1.0;
    s_.current_norm_uT += alpha * (norm_uT - s_.current_norm_uT);
    s_.current_dip_rad += alpha * (dip_rad - s_.current_dip_rad);
  }
  const double norm = s_.current_norm_uT;
  const double dip = s_.current_dip_rad;
  const double k_ref = std::min(1.0, dt / p.mag_ref_tau_s);

  const bool norm_ok = std::abs(norm - s_.ref_norm_uT) <= p.mag_norm_tolerance_uT;
  const bool dip_ok = std::abs(dip - s_.ref_dip_rad) <= p.dip_tolerance_rad;
  if (s_.ref_norm_uT > 0.0 && norm_ok && dip_ok && heading_consistent) {
    s_.undisturbed_s += dt;
    if (s_.undisturbed_s >= p.mag_min_undisturbed_s) {
      s_.disturbed = false;
      s_.ref_norm_uT += k_ref * (norm - s_.ref_norm_uT);
      s_.ref_dip_rad += k_ref * (dip - s_.ref_dip_rad);
    }
  } else {
    s_.undisturbed_s = 0.0;
    s_.disturbed = true;
  }

  // A consistent new field, seen while rotating, replaces the reference.
  const bool candidate_ok = std::abs(norm - s_.candidate_norm_uT) <= p.mag_norm_tolerance_uT &&
                            std::abs(dip - s_.candidate_dip_rad) <= p.dip_tolerance_rad;
  if (candidate_ok) {
    if (rate_rad_s >= p.mag_new_field_min_rate_rad_s)
      s_.candidate_s += dt;
    s_.candidate_norm_uT += k_ref * (norm - s_.candidate_norm_uT);
    s_.candidate_dip_rad += k_ref * (dip - s_.candidate_dip_rad);
    // Only a field whose norm or dip changed is new (a heading disagreement is not).
    if (s_.disturbed && !(norm_ok && dip_ok) && s_.candidate_s >= p.mag_new_field_s) {
      s_.ref_norm_uT = s_.candidate_norm_uT;
      s_.ref_dip_rad = s_.candidate_dip_rad;
      s_.disturbed = false;
      s_.undisturbed_s = p.mag_min_undisturbed_s;
      s_.candidate_s = 0.0;
      d.new_reference = true;
    }
  } else {
    s_.candidate_s = 0.0;
    s_.candidate_norm_uT = norm;
    s_.candidate_dip_rad = dip;
  }

  if (!s_.disturbed) {
    s_.rejected_s = std::max(0.0, s_.rejected_s - p.mag_rejection_factor * dt);
    return d;
  }
  if (s_.rejected_s > p.mag_max_rejection_s) {
    d.after_max_rejection = true;  // used, with less weight
    return d;
  }
  s_.rejected_s += dt;
  d.gate = !(s_.ref_norm_uT > 0.0) || !norm_ok ? GateDecision::kRejectedNorm
           : !dip_ok                           ? GateDecision::kRejectedDip
           : !heading_consistent               ? GateDecision::kRejectedInnovation
                                               : GateDecision::kHoldOff;
  return d;
}

}  // namespace sins::ahrs
