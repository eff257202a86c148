// chair-circle: the seed article's swivel-chair experiment. The chair goes round a regular
// polygon inscribed in a circle of radius R (level floor, counter-clockwise). Each chord: push
// (sin^2 acceleration bump, <= max_accel) -> glide (longer sin^2 deceleration bump down to rest)
// -> stop -> turn in place by 360°/sides (sin^2 yaw-rate bump) -> pause. Acceleration is never
// constant while moving (the bumps only touch zero at the push/glide junction), velocity is
// never constant while moving, and turns happen only while stopped.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/sim/motion.hpp"
#include "core/sim/smooth_profile.hpp"

namespace sins::sim {
namespace {

struct Segment {
  enum class Kind { Rest, Move, Turn } kind = Kind::Rest;
  double t0 = 0.0;
  double duration = 0.0;
  Eigen::Vector3d pos0 = Eigen::Vector3d::Zero();
  double yaw0 = 0.0;
  // Move: push bump (accel ap, time tp), then glide bump (decel ag, time tg).
  double ap = 0.0, tp = 0.0, ag = 0.0, tg = 0.0;
  // Turn: yaw-rate bump of peak omega over `duration`.
  double omega = 0.0;
};

class ChairCircleMotion final : public Motion {
 public:
  explicit ChairCircleMotion(const ScenarioConfig& cfg) : yaw_start_(cfg.yaw_deg * kDegToRad) {
    const int sides = static_cast<int>(std::lround(cfg.sides));
    const double turn = 2.0 * kPi / sides;
    const double chord = 2.0 * cfg.radius_m * std::sin(kPi / sides);
    const double tp = cfg.push_time_s;
    double tg = cfg.glide_time_s;
    // Distance of push+glide = ap tp (tp + tg) / 4 with ag tg = ap tp (ends at rest).
    auto pushAccel = [&](double glide) { return 4.0 * chord / (tp * (tp + glide)); };
    while (std::max(pushAccel(tg), pushAccel(tg) * tp / tg) > cfg.max_accel_m_s2)
      tg *= 1.01;
    const double ap = pushAccel(tg);
    const double ag = ap * tp / tg;

    double t = 0.0;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    double yaw = yaw_start_;
    auto add = [&](Segment s) {
      s.t0 = t;
      s.pos0 = pos;
      s.yaw0 = yaw;
      t += s.duration;
      segments_.push_back(s);
    };
    add({Segment::Kind::Rest, 0, cfg.initial_rest_s, {}, 0, 0, 0, 0, 0, 0});
    const long max_chords = std::lround(cfg.laps * sides);
    for (long chord_n = 0; t < cfg.duration_s && (max_chords == 0 || chord_n < max_chords);
         ++chord_n) {
      add({Segment::Kind::Move, 0, tp + tg, {}, 0, ap, tp, ag, tg, 0});
      pos += chord * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
      add({Segment::Kind::Rest, 0, cfg.stop_time_s, {}, 0, 0, 0, 0, 0, 0});
      add({Segment::Kind::Turn,
           0,
           cfg.turn_time_s,
           {},
           0,
           0,
           0,
           0,
           0,
           turn / (0.5 * cfg.turn_time_s)});
      yaw += turn;
      add({Segment::Kind::Rest, 0, cfg.pause_time_s, {}, 0, 0, 0, 0, 0, 0});
    }
    end_pos_ = pos;
    end_yaw_ = yaw;
  }

  TruthSample at(double t_s) const override {
    TruthSample s;
    s.t_s = t_s;
    // Last segment starting at or before t.
    auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                               [](double t, const Segment& seg) { return t < seg.t0; });
    const Segment& seg = (it == segments_.begin()) ? segments_.front() : *std::prev(it);
    const double tau = t_s - seg.t0;
    double yaw = seg.yaw0;
    s.pos_world_m = seg.pos0;
    if (tau > seg.duration) {  // past the end of the plan
      yaw = end_yaw_;
      s.pos_world_m = end_pos_;
    } else if (seg.kind == Segment::Kind::Move) {
      double a = 0.0, v = 0.0, x = 0.0;
      if (tau <= seg.tp) {
        const BumpIntegrals b = sinSquaredBump(tau, seg.tp);
        a = seg.ap * b.value;
        v = seg.ap * b.i1;
        x = seg.ap * b.i2;
      } else {
        const double u = tau - seg.tp;
        const double v1 = 0.5 * seg.ap * seg.tp;
        const double x1 = 0.25 * seg.ap * seg.tp * seg.tp;
        const BumpIntegrals g = sinSquaredBump(u, seg.tg);
        a = -seg.ag * g.value;
        v = v1 - seg.ag * g.i1;
        x = x1 + v1 * u - seg.ag * g.i2;
      }
      const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0.0);
      s.pos_world_m = seg.pos0 + x * dir;
      s.vel_world_m_s = v * dir;
      s.acc_world_m_s2 = a * dir;
      s.moving = tau > 0.0 && tau < seg.duration;
    } else if (seg.kind == Segment::Kind::Turn) {
      const BumpIntegrals b = sinSquaredBump(tau, seg.duration);
      yaw = seg.yaw0 + seg.omega * b.i1;
      s.omega_body_rad_s.z() = seg.omega * b.value;
      s.moving = tau > 0.0 && tau < seg.duration;
    }
    s.q_world_body = Quat(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return s;
  }

 private:
  double yaw_start_;
  std::vector<Segment> segments_;
  Eigen::Vector3d end_pos_ = Eigen::Vector3d::Zero();
  double end_yaw_ = 0.0;
};

}  // namespace

std::unique_ptr<Motion> makeChairCircleMotion(const ScenarioConfig& cfg) {
  return std::make_unique<ChairCircleMotion>(cfg);
}

}  // namespace sins::sim
