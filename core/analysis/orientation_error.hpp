#pragma once
// Accuracy of an estimated orientation against a reference (motion capture), with the metric of
// the BROAD benchmark (Laidig et al., Data 6(7) 72, 2021): e = q_est * conj(q_ref), both body ->
// the same Earth frame (z up), and per sample
//   total       = 2 acos |e_w|
//   heading     = 2 atan |e_z / e_w|          (the part of the error about the vertical)
//   inclination = 2 acos sqrt(e_w^2 + e_z^2)  (the part that tilts the vertical)
// RMSE over the samples marked as moving that have a finite reference.
#include <cstdint>
#include <string>
#include <vector>

#include "core/math/rotation.hpp"

namespace sins::analysis {

/// Error angles of one sample, rad.
struct OrientationErrorAngles {
  double total_rad = 0.0;
  double heading_rad = 0.0;
  double inclination_rad = 0.0;
};

/// The BROAD error angles between q_est_nav_body and q_ref_nav_body (both unit, any sign).
OrientationErrorAngles orientationError(const Quat& q_est_nav_body, const Quat& q_ref_nav_body);

/// One aligned sample of an evaluation.
struct OrientationPair {
  double t_s = 0.0;
  Quat q_est_nav_body = Quat::Identity();
  Quat q_ref_nav_body = Quat::Identity();
  bool ref_valid = true;  ///< false where the reference is missing (markers not seen)
  bool moving = true;     ///< the reference says the body moves (BROAD's movement flag)
};

/// RMSE of the three angles over a set of samples, rad, and how many samples entered it.
struct OrientationRmse {
  double total_rad = 0.0;
  double heading_rad = 0.0;
  double inclination_rad = 0.0;
  std::uint64_t samples = 0;
};

/// A contiguous stretch of samples with the same movement flag (a "phase" of the trial).
struct OrientationPhase {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  bool moving = true;
  OrientationRmse rmse;  ///< over its samples with a valid reference
};

struct OrientationEvaluation {
  OrientationRmse moving;          ///< the published figure: moving samples, valid reference
  OrientationRmse still;           ///< still samples, valid reference
  OrientationRmse all;             ///< every sample with a valid reference
  std::uint64_t samples = 0;       ///< pairs given
  std::uint64_t no_reference = 0;  ///< pairs without a valid reference (not evaluated)
  std::vector<OrientationPhase> phases;
  /// Per pair, the error angles (NaN where the reference is missing), for plots.
  std::vector<OrientationErrorAngles> per_sample;
};

/// Evaluates the pairs in time order. keep_per_sample: also fill per_sample.
OrientationEvaluation evaluateOrientation(const std::vector<OrientationPair>& pairs,
                                          bool keep_per_sample = false);

}  // namespace sins::analysis
