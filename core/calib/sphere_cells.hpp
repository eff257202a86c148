#pragma once
// 100 equal-area cells on the unit sphere, used for MotionCal-style coverage (gaps %, wobble %)
// and for the live "point this axis here next" hint.
//
// Layout: 10 bands of equal height in z (Archimedes: equal z-height means equal area on the
// sphere), each split into 10 equal longitude sectors. Every cell is exactly 4*pi/100 sr.
#include <Eigen/Core>
#include <array>

namespace sins::calib {

inline constexpr int kSphereBands = 10;
inline constexpr int kSphereSectors = 10;
inline constexpr int kSphereCellCount = kSphereBands * kSphereSectors;

using CellCounts = std::array<int, kSphereCellCount>;

/// Cell of a direction (need not be unit length); -1 for a zero or non-finite vector.
int sphereCellIndex(const Eigen::Vector3d& direction);

/// Unit vector at the centre of a cell (mid-height of its band, mid-longitude of its sector).
Eigen::Vector3d sphereCellCentre(int cell);

}  // namespace sins::calib
