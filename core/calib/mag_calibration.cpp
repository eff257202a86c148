#include "core/calib/mag_calibration.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "core/calib/mag_metrics.hpp"
#include "core/calib/mag_screening.hpp"
#include "core/calib/quadric_fit.hpp"

namespace sins::calib {
namespace {

constexpr std::size_t kMinPoints = 10;
// Relative thickness (sqrt of smallest/largest scatter eigenvalue) below which the cloud is a
// plane or a line: 0.1 % of its extent, far below any real tumble and above 15 nT noise on a
// planar 50 uT circle.
constexpr double kFlatRatio = 1e-3;

MagCalibrationResult failure(std::string error) {
  MagCalibrationResult r;
  r.error = std::move(error);
  return r;
}

std::string printf2(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[400];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

// Empty string if the cloud spans three dimensions, else the reason it does not. The scatter
// matrix about the mean is read off the quadric normals (column d holds sums of x^2, 2xy, ...).
std::string checkSpread(const QuadricNormals& normals) {
  const auto& S = normals.S;
  Eigen::Matrix3d scatter;
  scatter << S(0, 9), 0.5 * S(3, 9), 0.5 * S(4, 9),  //
      0.5 * S(3, 9), S(1, 9), 0.5 * S(5, 9),         //
      0.5 * S(4, 9), 0.5 * S(5, 9), S(2, 9);
  const Eigen::Vector3d lam =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .cwiseMax(0.0);
  if (!(lam(2) > 1e-18 * static_cast<double>(normals.count))) {
    return "all points are identical: the sensor did not move or is stuck";
  }
  if (std::sqrt(lam(1) / lam(2)) < kFlatRatio) {
    return "all points lie on a line: the sensor output changed along one direction only; "
           "check the wiring and rotate the sensor through all orientations";
  }
  if (std::sqrt(lam(0) / lam(2)) < kFlatRatio) {
    return "all points lie on a plane: the sensor was turned about one axis only; tilt it "
           "through all orientations (a sphere, not a circle)";
  }
  return {};
}

double coveredPercentAround(std::span<const Eigen::Vector3d> points,
                            const Eigen::Vector3d& centre) {
  CellCounts counts{};
  for (const auto& p : points) {
    const int cell = sphereCellIndex(p - centre);
    if (cell >= 0) {
      ++counts[static_cast<std::size_t>(cell)];
    }
  }
  const auto covered = std::count_if(counts.begin(), counts.end(), [](int n) { return n > 0; });
  return 100.0 * static_cast<double>(covered) / kSphereCellCount;
}

// Median of at most ~10,000 evenly strided values: plenty for a robust sigma, and it keeps
// the rejection pass linear and cheap at 100,000 points.
double medianOf(const std::vector<double>& values) {
  const std::size_t stride = std::max<std::size_t>(1, values.size() / 10000);
  std::vector<double> v;
  v.reserve(values.size() / stride + 1);
  for (std::size_t i = 0; i < values.size(); i += stride) {
    v.push_back(values[i]);
  }
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

const char* magModelName(MagModel model) {
  switch (model) {
    case MagModel::kAuto:
      return "auto";
    case MagModel::kOffsetOnly:
      return "offset";
    case MagModel::kDiagonal:
      return "diagonal";
    case MagModel::kFull:
      return "full";
  }
  return "unknown";
}

bool magModelFromName(const std::string& name, MagModel* model) {
  for (MagModel m :
       {MagModel::kAuto, MagModel::kOffsetOnly, MagModel::kDiagonal, MagModel::kFull}) {
    if (name == magModelName(m)) {
      *model = m;
      return true;
    }
  }
  return false;
}

namespace {

// The fit proper, on screened (finite, plausible) points.
MagCalibrationResult fitScreened(std::span<const Eigen::Vector3d> points,
                                 const MagCalibrationParams& params,
                                 std::span<const Eigen::Vector3d> acc_sensor) {
  const std::size_t n = points.size();
  if (n < kMinPoints) {
    return failure(printf2("only %.0f points: at least %.0f are needed for a calibration",
                           static_cast<double>(n), static_cast<double>(kMinPoints)));
  }
  // Conditioning on all points is kept for the refits: the origin only has to stay inside the
  // ellipsoid (see quadric_fit.hpp), which dropping a few outliers does not change.
  const Conditioning conditioning = computeConditioning(points);
  const QuadricNormals all_normals = accumulateQuadricNormals(points, conditioning);
  if (std::string spread = checkSpread(all_normals); !spread.empty()) {
    return failure(std::move(spread));
  }

  MagModel model = params.model;
  std::string reason;
  if (model == MagModel::kAuto) {
    const QuadricFit sphere = solveQuadric(all_normals, conditioning, MagModel::kOffsetOnly, 0.0);
    if (!sphere.ok) {
      return failure(sphere.error);
    }
    const double covered = coveredPercentAround(points, sphere.calibration.hard_iron_uT);
    const double dn = static_cast<double>(n);
    if (n >= params.min_points_full && covered >= params.min_coverage_full_percent) {
      model = MagModel::kFull;
      reason = printf2(
          "auto: %.0f points covering %.0f %% of the sphere (the full 10-parameter "
          "fit needs %.0f points and %.0f %%)",
          dn, covered, static_cast<double>(params.min_points_full),
          params.min_coverage_full_percent);
    } else if (n >= params.min_points_diagonal && covered >= params.min_coverage_diagonal_percent) {
      model = MagModel::kDiagonal;
      reason = printf2(
          "auto: %.0f points covering %.0f %% of the sphere are too few for the "
          "full fit (%.0f %% needed); fitted offset and per-axis scale "
          "(7 parameters)",
          dn, covered, params.min_coverage_full_percent);
    } else {
      model = MagModel::kOffsetOnly;
      reason = printf2(
          "auto: %.0f points covering %.0f %% of the sphere are too few for "
          "per-axis scales (%.0f %% needed); fitted the offset only (4 parameters)",
          dn, covered, params.min_coverage_diagonal_percent);
    }
  } else {
    reason = std::string("model '") + magModelName(model) + "' chosen by the caller";
  }

  // Fit, reject outliers on the radial residual, refit until the inlier set settles.
  std::vector<std::uint8_t> keep(n, 1);
  QuadricFit fit = solveQuadric(all_normals, conditioning, model, params.reference_field_uT);
  std::vector<double> residual(n);
  for (int iteration = 0; fit.ok && iteration < params.outlier_iterations; ++iteration) {
    for (std::size_t i = 0; i < n; ++i) {
      residual[i] = fit.calibration.applyInSensorFrame(points[i]).norm();
    }
    const double median = medianOf(residual);
    std::vector<double> deviation(n);
    for (std::size_t i = 0; i < n; ++i) {
      deviation[i] = std::abs(residual[i] - median);
    }
    const double sigma = std::max(1.4826 * medianOf(deviation), 1e-9 * fit.calibration.field_uT);
    std::vector<std::uint8_t> next(n);
    std::size_t inliers = 0;
    for (std::size_t i = 0; i < n; ++i) {
      next[i] = deviation[i] <= params.outlier_threshold_sigma * sigma ? 1 : 0;
      inliers += next[i];
    }
    if (static_cast<double>(n - inliers) > params.max_outlier_fraction * static_cast<double>(n) ||
        inliers < kMinPoints) {
      return failure(
          printf2("%.0f of %.0f points (%.0f %%) deviate from the fitted ellipsoid by "
                  "more than %.1f robust standard deviations: the recording was "
                  "disturbed; record again away from iron and magnets",
                  static_cast<double>(n - inliers), static_cast<double>(n),
                  100.0 * static_cast<double>(n - inliers) / static_cast<double>(n),
                  params.outlier_threshold_sigma));
    }
    if (next == keep) {
      break;
    }
    keep = std::move(next);
    fit = solveQuadric(removeRejectedPoints(all_normals, points, conditioning, keep), conditioning,
                       model, params.reference_field_uT);
  }
  if (!fit.ok) {
    return failure(fit.error);
  }

  MagCalibrationResult r;
  r.ok = true;
  r.calibration = fit.calibration;
  r.model_reason = std::move(reason);
  r.metrics = evaluateMagCalibrationOn(fit.calibration, points, keep, acc_sensor);
  r.metrics.condition_number = fit.condition_number;
  r.metrics.hard_iron_sigma_uT = fit.hard_iron_sigma_uT;
  r.acceptance = judgeMagCalibration(r.metrics, params);
  return r;
}

}  // namespace

MagCalibrationResult calibrateMagnetometer(std::span<const Eigen::Vector3d> points,
                                           const MagCalibrationParams& params,
                                           std::span<const Eigen::Vector3d> acc_sensor) {
  const std::size_t n = points.size();
  if (!acc_sensor.empty() && acc_sensor.size() != n) {
    return failure(
        printf2("%.0f accelerometer samples for %.0f magnetometer points: they must "
                "be paired one to one",
                static_cast<double>(acc_sensor.size()), static_cast<double>(n)));
  }
  const MagScreening screening = screenMagPoints(points);
  if (screening.rejected() == 0) {
    return fitScreened(points, params, acc_sensor);
  }
  if (static_cast<double>(screening.rejected()) >
      params.max_outlier_fraction * static_cast<double>(n)) {
    return failure(screening.describe() +
                   printf2(": more than %.0f %% of the %.0f points; check the sensor, its "
                           "wiring and the recording's units",
                           100.0 * params.max_outlier_fraction, static_cast<double>(n)));
  }
  std::vector<Eigen::Vector3d> kept_points;
  std::vector<Eigen::Vector3d> kept_acc;
  kept_points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (screening.keep[i]) {
      kept_points.push_back(points[i]);
      if (!acc_sensor.empty()) {
        kept_acc.push_back(acc_sensor[i]);
      }
    }
  }
  MagCalibrationResult r = fitScreened(kept_points, params, kept_acc);
  r.screening = screening.describe();
  if (!r.ok) {
    r.error = r.screening + "; then: " + r.error;
    return r;
  }
  r.metrics.sample_count = n;
  r.metrics.outlier_count = n - r.metrics.inlier_count;
  r.metrics.nonfinite_count = screening.nonfinite_count;
  r.metrics.far_count = screening.far_count;
  return r;
}

}  // namespace sins::calib
