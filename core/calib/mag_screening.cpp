#include "core/calib/mag_screening.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

std::string samples(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " sample" : " samples");
}

}  // namespace

MagScreening screenMagPoints(std::span<const Eigen::Vector3d> points, double far_factor) {
  MagScreening s;
  s.keep.assign(points.size(), 1);
  std::vector<double> axis[3];
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      s.keep[i] = 0;
      if (s.nonfinite_count++ == 0) {
        s.first_nonfinite = i;
      }
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      axis[a].push_back(points[i](a));
    }
  }
  if (axis[0].empty()) {
    return s;
  }
  s.centre_uT = Eigen::Vector3d(median(axis[0]), median(axis[1]), median(axis[2]));
  // Distances as max-scaled norms: |1e300 - c| must not overflow to inf and escape the test.
  std::vector<double> distance(points.size(), 0.0);
  std::vector<double> finite_distances;
  finite_distances.reserve(axis[0].size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (s.keep[i]) {
      distance[i] = (points[i] - s.centre_uT).stableNorm();
      finite_distances.push_back(distance[i]);
    }
  }
  s.median_distance_uT = median(std::move(finite_distances));
  s.far_limit_uT = far_factor * s.median_distance_uT;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (s.keep[i] && !(distance[i] <= s.far_limit_uT)) {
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
