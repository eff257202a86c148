#include "core/analysis/track_error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sins::analysis {
namespace {

TrackErrorStatus checkTrack(std::span<const TimedPosition> track) {
  for (std::size_t k = 0; k < track.size(); ++k) {
    if (!std::isfinite(track[k].t_s) || !track[k].pos_m.allFinite()) {
      return TrackErrorStatus::kNonFinite;
    }
    if (k > 0 && !(track[k].t_s > track[k - 1].t_s)) {
      return TrackErrorStatus::kTimeNotIncreasing;
    }
  }
  return TrackErrorStatus::kOk;
}

double percentOf(double error, double distance) {
  return distance > 0.0 ? 100.0 * error / distance : 0.0;
}

}  // namespace

const char* trackErrorStatusText(TrackErrorStatus status) {
  switch (status) {
    case TrackErrorStatus::kOk:
      return "ok";
    case TrackErrorStatus::kTooFewPoints:
      return "too few positions";
    case TrackErrorStatus::kNonFinite:
      return "NaN or Inf in a time or position";
    case TrackErrorStatus::kTimeNotIncreasing:
      return "track times are not strictly increasing";
    case TrackErrorStatus::kNoOverlap:
      return "the reference does not overlap the track in time";
    case TrackErrorStatus::kDegenerate:
      return "all matched positions coincide (rotation undefined)";
  }
  return "unknown";
}

ClosureError closureError(std::span<const TimedPosition> track) {
  ClosureError c;
  if (track.size() < 2) {
    return c;
  }
  c.status = checkTrack(track);
  if (c.status != TrackErrorStatus::kOk) {
    return c;
  }
  for (std::size_t k = 1; k < track.size(); ++k) {
    c.distance_m += (track[k].pos_m - track[k - 1].pos_m).norm();
  }
  const Eigen::Vector3d d = track.back().pos_m - track.front().pos_m;
  c.horizontal_m = d.head<2>().norm();
  c.error_3d_m = d.norm();
  c.horizontal_percent = percentOf(c.horizontal_m, c.distance_m);
  c.percent_3d = percentOf(c.error_3d_m, c.distance_m);
  return c;
}

Eigen::Vector2d RigidAlignment2d::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  return Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + translation_m;
}

RigidAlignment2d fitRigid2d(std::span<const Eigen::Vector2d> from,
                            std::span<const Eigen::Vector2d> to, TrackErrorStatus* status) {
  RigidAlignment2d a;
  if (from.size() != to.size() || from.size() < 2) {
    *status = TrackErrorStatus::kTooFewPoints;
    return a;
  }
  const double n = static_cast<double>(from.size());
  Eigen::Vector2d mean_from = Eigen::Vector2d::Zero(), mean_to = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < from.size(); ++k) {
    mean_from += from[k];
    mean_to += to[k];
  }
  mean_from /= n;
  mean_to /= n;
  // Minimising sum |R f + t - r|^2: t = mean_to - R mean_from, and the angle maximises
  // sum (r - mean_to) . R (f - mean_from) = cos(a) (Sxx + Syy) + sin(a) (Sxy - Syx).
  double dot = 0.0, cross = 0.0, spread = 0.0;
  for (std::size_t k = 0; k < from.size(); ++k) {
    const Eigen::Vector2d f = from[k] - mean_from;
    const Eigen::Vector2d r = to[k] - mean_to;
    dot += f.dot(r);
    cross += f.x() * r.y() - f.y() * r.x();
    spread += f.squaredNorm();
  }
  if (!(spread > 0.0) || (dot == 0.0 && cross == 0.0)) {
    *status = TrackErrorStatus::kDegenerate;
    return a;
  }
  a.rotation_rad = std::atan2(cross, dot);
  a.translation_m =
      mean_to - RigidAlignment2d{a.rotation_rad, Eigen::Vector2d::Zero()}.apply(mean_from);
  *status = TrackErrorStatus::kOk;
  return a;
}

TrackRmse trackRmse(std::span<const TimedPosition> track,
                    std::span<const TimedPosition> reference) {
  TrackRmse r;
  if (track.size() < 2 || reference.size() < 2) {
    return r;
  }
  r.status = checkTrack(track);
  if (r.status == TrackErrorStatus::kOk) {
    r.status = checkTrack(reference);
  }
  if (r.status != TrackErrorStatus::kOk) {
    return r;
  }
  // Both are time-ordered: one forward pass interpolates the track at each reference time.
  std::vector<Eigen::Vector3d> est, ref;
  std::size_t j = 1;
  for (const TimedPosition& p : reference) {
    if (p.t_s < track.front().t_s || p.t_s > track.back().t_s) {
      continue;
    }
    while (track[j].t_s < p.t_s) {
      ++j;
    }
    const TimedPosition& a = track[j - 1];
    const TimedPosition& b = track[j];
    const double u = (p.t_s - a.t_s) / (b.t_s - a.t_s);
    est.push_back(a.pos_m + u * (b.pos_m - a.pos_m));
    ref.push_back(p.pos_m);
  }
  r.pairs = est.size();
  if (r.pairs == 0) {
    r.status = TrackErrorStatus::kNoOverlap;
    return r;
  }
  std::vector<Eigen::Vector2d> est2(r.pairs), ref2(r.pairs);
  double dz_mean = 0.0;
  for (std::size_t k = 0; k < r.pairs; ++k) {
    est2[k] = est[k].head<2>();
    ref2[k] = ref[k].head<2>();
    dz_mean += (est[k].z() - ref[k].z()) / static_cast<double>(r.pairs);
  }
  r.alignment = fitRigid2d(est2, ref2, &r.status);
  if (r.status != TrackErrorStatus::kOk) {
    return r;
  }
  double sum_h = 0.0, sum_v = 0.0;
  for (std::size_t k = 0; k < r.pairs; ++k) {
    const double e = (r.alignment.apply(est2[k]) - ref2[k]).norm();
    const double ez = est[k].z() - ref[k].z() - dz_mean;
    sum_h += e * e;
    sum_v += ez * ez;
    r.horizontal_max_m = std::max(r.horizontal_max_m, e);
  }
  r.horizontal_rmse_m = std::sqrt(sum_h / static_cast<double>(r.pairs));
  r.vertical_rmse_m = std::sqrt(sum_v / static_cast<double>(r.pairs));
  return r;
}

}  // namespace sins::analysis
