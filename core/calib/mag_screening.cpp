#include "core/calib/mag_screening.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_set>

namespace sins::calib {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

Eigen::Vector3d medianCentre(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> axis[3];
  for (int a = 0; a < 3; ++a) {
    axis[a].reserve(points.size());
  }
  for (const auto& p : points) {
    for (int a = 0; a < 3; ++a) {
      axis[a].push_back(p(a));
    }
  }
  return {median(std::move(axis[0])), median(std::move(axis[1])), median(std::move(axis[2]))};
}

/// Median distance from `centre`; when more than half the points sit exactly on it (a sensor
/// that repeated one value), the median of the other distances, so the scale stays a radius.
double medianDistance(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centre) {
  std::vector<double> d;
  d.reserve(points.size());
  for (const auto& p : points) {
    d.push_back((p - centre).stableNorm());
  }
  const double m = median(d);
  if (m > 0.0) {
    return m;
  }
  std::erase(d, 0.0);
  return median(std::move(d));
}

/// The first point of each occupied cube of side `cell` (cells counted from `origin`; points
/// beyond 2^20 cells share the outermost ones, which is all a far point needs).
std::vector<Eigen::Vector3d> onePerCell(const std::vector<Eigen::Vector3d>& points,
                                        const Eigen::Vector3d& origin, double cell) {
  constexpr double kMaxIndex = 1 << 20;
  std::unordered_set<std::uint64_t> seen;
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) {
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      const double k =
          std::clamp(std::floor((p(a) - origin(a)) / cell), -kMaxIndex, kMaxIndex - 1.0);
      key = (key << 21) | static_cast<std::uint64_t>(static_cast<std::int64_t>(k + kMaxIndex));
    }
    if (seen.insert(key).second) {
      out.push_back(p);
    }
  }
  return out;
}

std::string samples(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " sample" : " samples");
}

}  // namespace

MagScreening screenMagPoints(std::span<const Eigen::Vector3d> points, double far_factor) {
  MagScreening s;
  s.keep.assign(points.size(), 1);
  std::vector<Eigen::Vector3d> finite;
  finite.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      s.keep[i] = 0;
      if (s.nonfinite_count++ == 0) {
        s.first_nonfinite = i;
      }
      continue;
    }
    finite.push_back(points[i]);
  }
  if (finite.empty()) {
    return s;
  }
  // First look: centre and radius of all finite points. A board that lay still for most of the
  // recording puts most points in one spot, so this radius can be the noise of that spot.
  const Eigen::Vector3d centre0 = medianCentre(finite);
  const double radius0 = medianDistance(finite, centre0);
  // Second look: one point per occupied cell of a grid half that radius wide, so that each
  // position counts once however long the board stayed there.
  const std::vector<Eigen::Vector3d> distinct =
      radius0 > 0.0 ? onePerCell(finite, centre0, 0.5 * radius0) : finite;
  s.centre_uT = medianCentre(distinct);
  s.median_distance_uT = medianDistance(distinct, s.centre_uT);
  s.distinct_count = distinct.size();
  s.far_limit_uT = far_factor * s.median_distance_uT;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Max-scaled norm: |1e300 - c| must not overflow to inf and escape the test.
    if (s.keep[i] && !((points[i] - s.centre_uT).stableNorm() <= s.far_limit_uT)) {
      s.keep[i] = 0;
      if (s.far_count++ == 0) {
        s.first_far = i;
      }
    }
  }
  return s;
}

std::string MagScreening::describe() const {
  std::string text;
  char buf[240];
  if (far_count > 0) {
    std::snprintf(buf, sizeof buf,
                  " far outside the field (more than %.1f uT from the median centre, %.0f times "
                  "the median radius %.1f uT; the first is sample %zu), rejected",
                  far_limit_uT, median_distance_uT > 0.0 ? far_limit_uT / median_distance_uT : 0.0,
                  median_distance_uT, first_far);
    text += samples(far_count) + buf;
  }
  if (nonfinite_count > 0) {
    std::snprintf(buf, sizeof buf,
                  " not finite (NaN or infinite; the first is sample %zu), rejected",
                  first_nonfinite);
    text += (text.empty() ? "" : "; ") + samples(nonfinite_count) + buf;
  }
  return text;
}

}  // namespace sins::calib
