#pragma once
// Accuracy of a position track: the closure error of a loop (it ends where it started) and the
// RMSE against a reference track after the 2-D rigid alignment (rotation about the vertical and
// horizontal translation, least squares) that a dead-reckoning frame needs: its heading and
// origin are arbitrary. Plain C++ + Eigen.
#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace sins::analysis {

/// One timed position (navigation frame, z up or down; only x, y enter the 2-D alignment), m.
struct TimedPosition {
  double t_s = 0.0;
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();
};

enum class TrackErrorStatus : std::uint8_t {
  kOk,
  kTooFewPoints,       ///< closure: fewer than 2 positions; RMSE: fewer than 2 matched pairs
  kNonFinite,          ///< NaN/Inf in a time or position
  kTimeNotIncreasing,  ///< a track's times are not strictly increasing
  kNoOverlap,          ///< the reference times do not fall within the track's time span
  kDegenerate,         ///< all matched positions coincide: the rotation is undefined
};
const char* trackErrorStatusText(TrackErrorStatus status);

struct ClosureError {
  TrackErrorStatus status = TrackErrorStatus::kTooFewPoints;
  double horizontal_m = 0.0;  ///< |end - start| in x, y
  double error_3d_m = 0.0;    ///< |end - start|
  double distance_m = 0.0;    ///< path length (sum of the steps), 3-D
  /// Closure as % of the distance (0 when the distance is 0).
  double horizontal_percent = 0.0;
  double percent_3d = 0.0;
};

/// Closure of a loop: the last position against the first one.
ClosureError closureError(std::span<const TimedPosition> track);

/// p_ref ~ R(rotation_rad) p_track + translation_m, in x, y.
struct RigidAlignment2d {
  double rotation_rad = 0.0;
  Eigen::Vector2d translation_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

/// Least-squares rotation + translation taking `from` onto `to` (same length, >= 2 points not
/// all equal; else status is set). Closed form: the angle of the 2-D cross-covariance.
RigidAlignment2d fitRigid2d(std::span<const Eigen::Vector2d> from,
                            std::span<const Eigen::Vector2d> to, TrackErrorStatus* status);

struct TrackRmse {
  TrackErrorStatus status = TrackErrorStatus::kTooFewPoints;
  RigidAlignment2d alignment;
  std::size_t pairs = 0;           ///< reference samples matched with the track
  double horizontal_rmse_m = 0.0;  ///< after the alignment
  double horizontal_max_m = 0.0;
  /// RMSE of z after removing the mean z offset (heights have an arbitrary origin too).
  double vertical_rmse_m = 0.0;
};

/// Matches every reference sample inside the track's time span with the track linearly
/// interpolated at its time, aligns the track to the reference in 2-D and returns the errors.
TrackRmse trackRmse(std::span<const TimedPosition> track, std::span<const TimedPosition> reference);

}  // namespace sins::analysis
