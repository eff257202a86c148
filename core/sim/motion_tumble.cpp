// calibration-tumble: a hand turning the sensor through all directions. Poses are chosen so the
// body's "up" direction visits points spread evenly over the sphere (Fibonacci lattice, visited
// nearest-first) with a changing heading; between poses the sensor rotates about one fixed body
// axis with a sin^2 rate profile (exact attitude), then stops still. Position stays at the
// origin (rotation about the sensor's own centre).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/sim/motion.hpp"
#include "core/sim/smooth_profile.hpp"

namespace sins::sim {
namespace {

struct RotationSegment {
  double t0 = 0.0;
  double duration = 0.0;
  Quat q0 = Quat::Identity();
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitX();
  double peak_rate = 0.0;  ///< rad/s; 0 for a still segment
};

// Up directions (body frame) spread over the sphere, ordered nearest-first from +z.
std::vector<Eigen::Vector3d> poseDirections(int n) {
  std::vector<Eigen::Vector3d> pts;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    pts.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  std::vector<Eigen::Vector3d> ordered;
  Eigen::Vector3d cur = Eigen::Vector3d::UnitZ();
  while (!pts.empty()) {
    auto best = std::max_element(pts.begin(), pts.end(), [&](const auto& a, const auto& b) {
      return a.dot(cur) < b.dot(cur);
    });
    cur = *best;
    ordered.push_back(cur);
    pts.erase(best);
  }
  return ordered;
}

class TumbleMotion final : public Motion {
 public:
  explicit TumbleMotion(const ScenarioConfig& cfg) {
    const double peak = cfg.tumble_rate_deg_s * kDegToRad;
    const std::vector<Eigen::Vector3d> dirs = poseDirections(static_cast<int>(cfg.poses));
    Quat q = quatFromDcm(dcmFromEuler(
        {cfg.roll_deg * kDegToRad, cfg.pitch_deg * kDegToRad, cfg.yaw_deg * kDegToRad}));
    const double yaw0 = cfg.yaw_deg * kDegToRad;
    double t = 0.0;
    auto still = [&](double duration) {
      segments_.push_back({t, duration, q, Eigen::Vector3d::UnitX(), 0.0});
      t += duration;
    };
    still(cfg.initial_rest_s);
    for (std::size_t k = 0; t < cfg.duration_s; ++k) {
      const Eigen::Vector3d& up_body = dirs[k % dirs.size()];
      // Target: body up_body maps to world +z, then a heading twist of 97° per pose.
      const Quat align = Quat::FromTwoVectors(up_body, Eigen::Vector3d::UnitZ());
      const double yaw = yaw0 + static_cast<double>(k + 1) * 97.0 * kDegToRad;
      const Quat target = Quat(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * align;
      const Eigen::Vector3d rotvec = rotationVectorFromQuat(q.conjugate() * target);
      const double angle = rotvec.norm();
      if (angle > 1e-9) {
        // angle = peak * T / 2 for a sin^2 rate bump; at least 0.5 s per move.
        const double duration = std::max(0.5, 2.0 * angle / peak);
        segments_.push_back({t, duration, q, rotvec / angle, 2.0 * angle / duration});
        t += duration;
        q = (q * quatFromRotationVector(rotvec)).normalized();
      }
      still(cfg.tumble_stop_s);
    }
    end_q_ = q;
  }

  TruthSample at(double t_s) const override {
    TruthSample s;
    s.t_s = t_s;
    auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                               [](double t, const RotationSegment& seg) { return t < seg.t0; });
    const RotationSegment& seg = (it == segments_.begin()) ? segments_.front() : *std::prev(it);
    const double tau = t_s - seg.t0;
    if (tau > seg.duration && it == segments_.end()) {
      s.q_world_body = end_q_;
      return s;
    }
    s.q_world_body = seg.q0;
    if (seg.peak_rate > 0.0) {
      const BumpIntegrals b = sinSquaredBump(tau, seg.duration);
      s.q_world_body = seg.q0 * quatFromRotationVector(seg.axis_body * (seg.peak_rate * b.i1));
      s.omega_body_rad_s = seg.axis_body * (seg.peak_rate * b.value);
      s.moving = tau > 0.0 && tau < seg.duration;
    }
    return s;
  }

 private:
  std::vector<RotationSegment> segments_;
  Quat end_q_ = Quat::Identity();
};

}  // namespace

std::unique_ptr<Motion> makeTumbleMotion(const ScenarioConfig& cfg) {
  return std::make_unique<TumbleMotion>(cfg);
}

}  // namespace sins::sim
