#pragma once
// Screening of raw magnetometer points before anything is computed from them (conditioning,
// spread, coverage, model choice): values that cannot be a measurement of the Earth's field.
//
// A point is rejected when it is not finite, or when its distance from a robust centre (the
// per-axis median) exceeds far_factor times the median distance. The median distance is the
// field radius seen from that centre; an ellipsoid with a 3 : 1 soft iron seen from a centre one
// radius off still has every point within 4 radii, so real points never reach the default
// factor, while a spike (1000 uT in a 53 uT field), a saturated axis or a corrupt word (1e30)
// is far beyond it. Moderate disturbances are left to the residual test after the fit.
//
// Centre and radius come from the distinct positions, one point per cell of a grid half the
// first-look radius wide: a recording in which the board lay still for most of the time would
// otherwise give the noise of the resting spot as the radius and reject the rest of the sphere.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sins::calib {

/// Why a point was rejected before the fit; typed, for code and tests.
struct MagScreening {
  std::vector<std::uint8_t> keep;  ///< one flag per point (1 = usable)
  std::size_t nonfinite_count = 0;
  std::size_t far_count = 0;
  std::size_t first_nonfinite = 0;  ///< index of the first non-finite point (if any)
  std::size_t first_far = 0;        ///< index of the first far point (if any)
  Eigen::Vector3d centre_uT = Eigen::Vector3d::Zero();  ///< per-axis median of finite points
  double median_distance_uT = 0.0;                      ///< median |m - centre|, distinct points
  std::size_t distinct_count = 0;  ///< distinct positions the centre and radius come from
  double far_limit_uT = 0.0;       ///< far_factor * median distance

  std::size_t rejected() const { return nonfinite_count + far_count; }
  /// "3 samples far outside the field (...), rejected; 1 sample not finite (...), rejected";
  /// empty when nothing was rejected.
  std::string describe() const;
};

/// Flags the points that cannot be measurements (see the file comment).
MagScreening screenMagPoints(std::span<const Eigen::Vector3d> points_uT, double far_factor = 6.0);

}  // namespace sins::calib
