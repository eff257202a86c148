#include "core/calib/sphere_cells.hpp"

#include <algorithm>
#include <cmath>

#include "core/types/samples.hpp"

namespace sins::calib {

int sphereCellIndex(const Eigen::Vector3d& direction) {
  const double norm = direction.norm();
  if (!std::isfinite(norm) || norm <= 0.0) {
    return -1;
  }
  const double z = std::clamp(direction.z() / norm, -1.0, 1.0);
  const int band = std::clamp(static_cast<int>(std::floor((z + 1.0) * 0.5 * kSphereBands)), 0,
                              kSphereBands - 1);
  const double lon = std::atan2(direction.y(), direction.x());  // [-pi, pi]
  const int sector =
      std::clamp(static_cast<int>(std::floor((lon + kPi) / (2.0 * kPi) * kSphereSectors)), 0,
                 kSphereSectors - 1);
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
