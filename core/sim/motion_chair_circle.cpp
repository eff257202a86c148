// chair-circle: the seed article's swivel-chair experiment. The chair goes round a regular
// polygon inscribed in a circle of radius R (level floor, counter-clockwise). Each chord: push
// (sin^2 acceleration bump, <= max_accel) -> glide (sin^2 deceleration bumps of <= 1.3 s each,
// down to rest)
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

// One sin^2 acceleration bump along the chord, with the speed and distance at its start.
struct AccelBump {
  double t0 = 0.0, duration = 0.0, amplitude = 0.0, v0 = 0.0, x0 = 0.0;
};

// Push bump then the glide split into sub-bumps no longer than kMaxGlideBump_s: one long sin^2
// deceleration would stay near its peak (within 0.1 m/s^2) for more than 0.5 s.
constexpr double kMaxGlideBump_s = 1.3;

std::vector<AccelBump> chordProfile(double ap, double tp, double tg) {
  const int n = static_cast<int>(std::ceil(tg / kMaxGlideBump_s));
  const double ag = ap * tp / tg;  // the glide removes the push's speed: sum A T / 2 = 0
  std::vector<AccelBump> bumps;
  double t = 0.0, v = 0.0, x = 0.0;
  auto add = [&](double duration, double amplitude) {
    bumps.push_back({t, duration, amplitude, v, x});
    x += v * duration + 0.25 * amplitude * duration * duration;
    v += 0.5 * amplitude * duration;
    t += duration;
  };
  add(tp, ap);
  for (int i = 0; i < n; ++i)
    add(tg / n, -ag);
  bumps.push_back({t, 0.0, 0.0, 0.0, x});  // end marker: at rest, total distance
  return bumps;
}

struct Segment {
  enum class Kind { Rest, Move, Turn } kind = Kind::Rest;
  double t0 = 0.0;
  double duration = 0.0;
  Eigen::Vector3d pos0 = Eigen::Vector3d::Zero();
  double yaw0 = 0.0;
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
    // Distance is linear in the push acceleration: scale a unit profile to the chord, and
    // lengthen the glide until both push and glide respect max_accel.
    auto pushAccel = [&](double glide) { return chord / chordProfile(1.0, tp, glide).back().x0; };
    while (std::max(pushAccel(tg), pushAccel(tg) * tp / tg) > cfg.max_accel_m_s2)
      tg *= 1.01;
    profile_ = chordProfile(pushAccel(tg), tp, tg);
    const double move_time = tp + tg;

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
    add({Segment::Kind::Rest, 0, cfg.initial_rest_s, {}, 0, 0});
    const long max_chords = std::lround(cfg.laps * sides);
    for (long chord_n = 0; t < cfg.duration_s && (max_chords == 0 || chord_n < max_chords);
         ++chord_n) {
      add({Segment::Kind::Move, 0, move_time, {}, 0, 0});
      pos += chord * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
      add({Segment::Kind::Rest, 0, cfg.stop_time_s, {}, 0, 0});
      add({Segment::Kind::Turn, 0, cfg.turn_time_s, {}, 0, turn / (0.5 * cfg.turn_time_s)});
      yaw += turn;
      add({Segment::Kind::Rest, 0, cfg.pause_time_s, {}, 0, 0});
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
      std::size_t k = 0;
      while (k + 2 < profile_.size() && tau >= profile_[k + 1].t0)
        ++k;
      const AccelBump& bump = profile_[k];
      const double u = tau - bump.t0;
      const BumpIntegrals b = sinSquaredBump(u, bump.duration);
      const double a = bump.amplitude * b.value;
      const double v = bump.v0 + bump.amplitude * b.i1;
      const double x = bump.x0 + bump.v0 * u + bump.amplitude * b.i2;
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
  std::vector<AccelBump> profile_;  ///< acceleration along every chord (same for all)
  std::vector<Segment> segments_;
  Eigen::Vector3d end_pos_ = Eigen::Vector3d::Zero();
  double end_yaw_ = 0.0;
};

}  // namespace

std::unique_ptr<Motion> makeChairCircleMotion(const ScenarioConfig& cfg) {
  return std::make_unique<ChairCircleMotion>(cfg);
}

}  // namespace sins::sim
