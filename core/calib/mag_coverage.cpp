#include "core/calib/mag_coverage.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/types/samples.hpp"

namespace sins::calib {

Eigen::Vector3d MagCoverage::directionOf(const Eigen::Vector3d& m_raw_uT) const {
  if (state_.calibration) {
    return state_.calibration->apply(m_raw_uT);
  }
  return m_raw_uT - state_.binning_centre_uT;
}

void MagCoverage::rebin() {
  state_.counts.fill(0);
  for (const auto& p : state_.points_uT) {
    const int cell = sphereCellIndex(directionOf(p));
    if (cell >= 0) {
      ++state_.counts[static_cast<std::size_t>(cell)];
    }
  }
}

bool MagCoverage::addPoint(const Eigen::Vector3d& m_raw_uT) {
  if (!m_raw_uT.allFinite()) {
    ++state_.rejected_count;
    return false;
  }
  state_.points_uT.push_back(m_raw_uT);
  if (!state_.calibration) {
    state_.min_uT = state_.min_uT.cwiseMin(m_raw_uT);
    state_.max_uT = state_.max_uT.cwiseMax(m_raw_uT);
    const Eigen::Vector3d centre = 0.5 * (state_.min_uT + state_.max_uT);
    const double radius = (state_.max_uT - state_.min_uT).sum() / 6.0;  // mean half-range
    if ((centre - state_.binning_centre_uT).norm() > params_.recentre_fraction * radius) {
      state_.binning_centre_uT = centre;
      rebin();
      return true;
    }
  }
  const int cell = sphereCellIndex(directionOf(m_raw_uT));
  if (cell >= 0) {
    ++state_.counts[static_cast<std::size_t>(cell)];
  }
  return true;
}

void MagCoverage::setCalibration(const MagCalibration& calibration) {
  state_.calibration = calibration;
  state_.binning_centre_uT = calibration.hard_iron_uT;
  rebin();
}

int MagCoverage::coveredCells() const {
  return static_cast<int>(std::count_if(state_.counts.begin(), state_.counts.end(),
                                        [&](int n) { return n >= params_.min_points_per_cell; }));
}

Eigen::Vector3d MagCoverage::nextDirection() const {
  if (state_.points_uT.empty()) {
    return Eigen::Vector3d::Zero();
  }
  std::array<bool, kSphereCellCount> empty{};
  for (int c = 0; c < kSphereCellCount; ++c) {
    empty[static_cast<std::size_t>(c)] =
        state_.counts[static_cast<std::size_t>(c)] < params_.min_points_per_cell;
  }
  // The middle of the largest hole: the empty cell whose centre is farthest from every covered
  // cell (the centre of the largest empty cap, sampled at the 100 cell centres).
  // The two poles are candidates too: no cell centre lies on them, and a polar hole (the board
  // never turned upside down) is the most common one.
  std::array<Eigen::Vector3d, kSphereCellCount + 2> candidates;
  candidates[0] = Eigen::Vector3d::UnitZ();
  candidates[1] = -Eigen::Vector3d::UnitZ();
  for (int c = 0; c < kSphereCellCount; ++c) {
    candidates[static_cast<std::size_t>(c) + 2] = sphereCellCentre(c);
  }
  double best_distance = -1.0;
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& centre : candidates) {
    if (!empty[static_cast<std::size_t>(sphereCellIndex(centre))]) {
      continue;
    }
    double nearest = 4.0;  // smallest chord to a covered cell
    for (int o = 0; o < kSphereCellCount; ++o) {
      if (!empty[static_cast<std::size_t>(o)]) {
        nearest = std::min(nearest, (centre - sphereCellCentre(o)).norm());
      }
    }
    if (nearest > best_distance) {
      best_distance = nearest;
      best = centre;
    }
  }
  return best;
}

std::string describeSensorAxis(const Eigen::Vector3d& d) {
  static constexpr const char* kAxis[3] = {"X", "Y", "Z"};
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(d(a)) > std::abs(d(b)); });
  auto label = [&](int axis) { return std::string(d(axis) >= 0.0 ? "+" : "-") + kAxis[axis]; };
  std::string text = label(order[0]);
  // Mention the second axis when the direction is more than ~22 degrees away from the first.
  if (std::abs(d(order[1])) > 0.4 * std::abs(d(order[0]))) {
    text += " tilted towards " + label(order[1]);
  }
  return text;
}

std::string MagCoverage::nextDirectionSentence() const {
  if (state_.points_uT.empty()) {
    return "Start turning the board slowly through all orientations.";
  }
  const Eigen::Vector3d d = nextDirection();
  if (d.isZero()) {
    return "Every orientation is covered; you can stop turning the board.";
  }
  return "Turn the board so that its " + describeSensorAxis(d) +
         " axis points along the Earth's field (down and towards magnetic north in the "
         "northern hemisphere, up and north in the southern), then hold it there for a moment.";
}

}  // namespace sins::calib
