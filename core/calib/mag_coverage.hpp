#pragma once
// Live sphere coverage for the calibration wizard: add raw points one at a time, read per-cell
// counts, the % covered, and where to point the board next.
//
// Cells are the 100 equal-area cells of sphere_cells.hpp, computed in the sensor frame on the
// approximately centred direction m_raw - centre (or W (m_raw - b) once a calibration is set).
// Before a fit exists the centre is the per-axis min/max midpoint of the points so far: O(1) per
// point, and within a few % of the hard iron as soon as each axis has seen both of its extremes,
// which is all that binning needs. The counts are recomputed from the stored points whenever
// that centre moves by more than recentre_fraction of the radius estimate.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/calib/mag_calibration.hpp"
#include "core/calib/sphere_cells.hpp"

namespace sins::calib {

struct MagCoverageParams {
  int min_points_per_cell = 1;      ///< a cell counts as covered from this many points
  double recentre_fraction = 0.02;  ///< rebin when the centre moves by this x radius
};

/// Where the centred direction comes from.
enum class CoverageCentre {
  kMinMaxMidpoint,  ///< running per-axis (min + max) / 2, no fit yet
  kCalibration,     ///< a calibration set with setCalibration
};

struct MagCoverageState {
  std::vector<Eigen::Vector3d> points_uT;  ///< every finite point added
  std::size_t rejected_count = 0;          ///< non-finite points refused by addPoint
  Eigen::Vector3d min_uT = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max_uT = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  std::optional<MagCalibration> calibration;                    ///< set by setCalibration
  Eigen::Vector3d binning_centre_uT = Eigen::Vector3d::Zero();  ///< centre the counts use
  CellCounts counts{};
};

class MagCoverage {
 public:
  explicit MagCoverage(const MagCoverageParams& params = {}) : params_(params) {}

  /// Adds one raw point (uT, sensor frame); false (and counted) for NaN/Inf.
  bool addPoint(const Eigen::Vector3d& m_raw_uT);
  /// Uses a fitted calibration for the directions from now on (all points are rebinned).
  void setCalibration(const MagCalibration& calibration);
  void clear() { state_ = MagCoverageState{}; }

  const CellCounts& cellCounts() const { return state_.counts; }
  int coveredCells() const;
  double coveredPercent() const { return 100.0 * coveredCells() / kSphereCellCount; }
  /// The centre the directions are taken from, and where it comes from.
  Eigen::Vector3d centre_uT() const { return state_.binning_centre_uT; }
  CoverageCentre centreSource() const {
    return state_.calibration ? CoverageCentre::kCalibration : CoverageCentre::kMinMaxMidpoint;
  }

  /// Unit vector (sensor frame) the measured field should point along next: the middle of the
  /// largest uncovered region. Zero when every cell is covered or no point was added.
  Eigen::Vector3d nextDirection() const;
  /// nextDirection() in words for the wizard, e.g. "Turn the board so that its +Z axis points
  /// along the Earth's field ...". Says so when the sphere is covered.
  std::string nextDirectionSentence() const;

  const MagCoverageState& state() const { return state_; }
  const MagCoverageParams& params() const { return params_; }

 private:
  Eigen::Vector3d directionOf(const Eigen::Vector3d& m_raw_uT) const;
  void rebin();

  MagCoverageParams params_;
  MagCoverageState state_;
};

/// A sensor-frame direction in words: "+Z", "-X tilted towards +Y", ...
std::string describeSensorAxis(const Eigen::Vector3d& direction);

}  // namespace sins::calib
