#include "core/analysis/orientation_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sins::analysis {
namespace {

struct SumSquares {
  double total = 0.0, heading = 0.0, inclination = 0.0;
  std::uint64_t n = 0;

  void add(const OrientationErrorAngles& e) {
    total += e.total_rad * e.total_rad;
    heading += e.heading_rad * e.heading_rad;
    inclination += e.inclination_rad * e.inclination_rad;
    ++n;
  }
  OrientationRmse rmse() const {
    OrientationRmse r;
    r.samples = n;
    if (n == 0)
      return r;
    r.total_rad = std::sqrt(total / static_cast<double>(n));
    r.heading_rad = std::sqrt(heading / static_cast<double>(n));
    r.inclination_rad = std::sqrt(inclination / static_cast<double>(n));
    return r;
  }
};

}  // namespace

OrientationErrorAngles orientationError(const Quat& q_est_nav_body, const Quat& q_ref_nav_body) {
  const Quat e = q_est_nav_body.normalized() * q_ref_nav_body.normalized().conjugate();
  const double w = std::abs(e.w());
  const double z = std::abs(e.z());
  OrientationErrorAngles a;
  a.total_rad = 2.0 * std::acos(std::min(1.0, w));
  a.heading_rad = 2.0 * std::atan2(z, w);  // atan(|z/w|), defined for w = 0 too
  a.inclination_rad = 2.0 * std::acos(std::min(1.0, std::sqrt(w * w + z * z)));
  return a;
}

OrientationEvaluation evaluateOrientation(const std::vector<OrientationPair>& pairs,
                                          bool keep_per_sample) {
  OrientationEvaluation ev;
  ev.samples = pairs.size();
  if (keep_per_sample)
    ev.per_sample.reserve(pairs.size());
  SumSquares moving, still, all, phase;
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const OrientationPair& p = pairs[i];
    if (ev.phases.empty() || ev.phases.back().moving != p.moving) {
      if (!ev.phases.empty())
        ev.phases.back().rmse = phase.rmse();
      phase = SumSquares{};
      ev.phases.push_back(OrientationPhase{p.t_s, p.t_s, p.moving, {}});
    }
    ev.phases.back().t_end_s = p.t_s;
    const bool valid = p.ref_valid && p.q_ref_nav_body.coeffs().allFinite() &&
                       p.q_est_nav_body.coeffs().allFinite() &&
                       p.q_ref_nav_body.squaredNorm() > 0.0 && p.q_est_nav_body.squaredNorm() > 0.0;
    if (!valid) {
      ++ev.no_reference;
      if (keep_per_sample)
        ev.per_sample.push_back(OrientationErrorAngles{kNan, kNan, kNan});
      continue;
    }
    const OrientationErrorAngles e = orientationError(p.q_est_nav_body, p.q_ref_nav_body);
    all.add(e);
    phase.add(e);
    (p.moving ? moving : still).add(e);
    if (keep_per_sample)
      ev.per_sample.push_back(e);
  }
  if (!ev.phases.empty())
    ev.phases.back().rmse = phase.rmse();
  ev.moving = moving.rmse();
  ev.still = still.rmse();
  ev.all = all.rmse();
  return ev;
}

}  // namespace sins::analysis
