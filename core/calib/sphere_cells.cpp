#include "core/calib/sphere_cells.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/types/samples.hpp"

namespace sins::calib {
namespace {

// Monotonic in atan2(y, x) over (-pi, pi]: values in (-2, 2], -2 towards -x from below.
double pseudoAngle(double x, double y) {
  const double sum = std::abs(x) + std::abs(y);
  if (sum == 0.0) {
    return 0.0;
  }
  const double p = 1.0 - x / sum;  // [0, 2]: 0 at +x, 2 at -x
  return y >= 0.0 ? p : -p;
}

}  // namespace

int sphereCellIndex(const Eigen::Vector3d& direction) {
  const double norm = direction.norm();
  if (!std::isfinite(norm) || norm <= 0.0) {
    return -1;
  }
  const double z = std::clamp(direction.z() / norm, -1.0, 1.0);
  const int band =
      std::clamp(static_cast<int>(std::floor((z + 1.0) * 0.5 * kSphereBands)), 0, kSphereBands - 1);
  // Sector by a pseudo-angle (monotonic in atan2, no trigonometry per point) compared with
  // the sector boundaries' pseudo-angles: the same sectors as atan2, several times faster.
  static const std::array<double, kSphereSectors - 1> kBoundaries = [] {
    std::array<double, kSphereSectors - 1> b{};
    for (int k = 1; k < kSphereSectors; ++k) {
      const double lon = -kPi + k * (2.0 * kPi / kSphereSectors);
      b[static_cast<std::size_t>(k - 1)] = pseudoAngle(std::cos(lon), std::sin(lon));
    }
    return b;
  }();
  const double p = pseudoAngle(direction.x(), direction.y());
  const int sector = static_cast<int>(std::upper_bound(kBoundaries.begin(), kBoundaries.end(), p) -
                                      kBoundaries.begin());
  return band * kSphereSectors + sector;
}

Eigen::Vector3d sphereCellCentre(int cell) {
  const int band = cell / kSphereSectors;
  const int sector = cell % kSphereSectors;
  const double z = -1.0 + (band + 0.5) * (2.0 / kSphereBands);
  const double lon = -kPi + (sector + 0.5) * (2.0 * kPi / kSphereSectors);
  const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {rho * std::cos(lon), rho * std::sin(lon), z};
}

}  // namespace sins::calib
