// figure-eight: free 3-D motion with rotation while moving (beyond the seed article's
// assumptions). The path is a Gerono lemniscate x = a sin s, y = a sin s cos s (turned so the
// start heading is yaw_deg), heave z = h sin 3s, heading along the path tangent, roll
// bank·sin 2s·r and pitch pitch·sin 3s·r where r = ṡ/ω ramps 0 → 1 → 0. The path parameter s
// runs at ω = 2π/period between smooth ramps (ṡ = ω (u − sin 2πu / 2π)), after initial_rest_s
// of rest and before as much rest at the end. Everything is analytic in s, ṡ, s̈.
#include <cmath>

#include "core/sim/motion.hpp"

namespace sins::sim {
namespace {

struct PathParam {
  double s = 0.0, s_dot = 0.0, s_ddot = 0.0;
};

class FigureEightMotion final : public Motion {
 public:
  explicit FigureEightMotion(const ScenarioConfig& cfg)
      : a_(cfg.eight_size_m),
        h_(cfg.eight_height_m),
        bank_(cfg.eight_bank_deg * kDegToRad),
        pitch_(cfg.eight_pitch_deg * kDegToRad),
        omega_(2.0 * kPi / cfg.eight_period_s),
        rest_(cfg.initial_rest_s),
        ramp_(cfg.ramp_s),
        turn_(cfg.yaw_deg * kDegToRad - kPi / 4.0) {
    cruise_ = std::max(0.0, cfg.duration_s - 2.0 * rest_ - 2.0 * ramp_);
  }

  TruthSample at(double t_s) const override {
    const PathParam p = param(t_s);
    const double s = p.s, sd = p.s_dot, sdd = p.s_ddot;
    const double r = sd / omega_, r_dot = sdd / omega_;
    // Path in the unrotated frame, derivatives with respect to s.
    const double x1 = a_ * std::cos(s), y1 = a_ * std::cos(2.0 * s);
    const double x2 = -a_ * std::sin(s), y2 = -2.0 * a_ * std::sin(2.0 * s);
    const Eigen::Vector3d pos(a_ * std::sin(s), 0.5 * a_ * std::sin(2.0 * s),
                              h_ * std::sin(3.0 * s));
    const Eigen::Vector3d d1(x1, y1, 3.0 * h_ * std::cos(3.0 * s));
    const Eigen::Vector3d d2(x2, y2, -9.0 * h_ * std::sin(3.0 * s));
    const Eigen::Matrix3d R(Eigen::AngleAxisd(turn_, Eigen::Vector3d::UnitZ()));

    TruthSample out;
    out.t_s = t_s;
    out.pos_world_m = R * pos;
    out.vel_world_m_s = R * (d1 * sd);
    out.acc_world_m_s2 = R * (d2 * sd * sd + d1 * sdd);
    out.moving = sd > 0.0;

    // Attitude: heading along the horizontal tangent (never degenerate: x1, y1 never both 0).
    const double yaw = turn_ + std::atan2(y1, x1);
    const double yaw_dot = (x1 * y2 - y1 * x2) / (x1 * x1 + y1 * y1) * sd;
    const double roll = bank_ * std::sin(2.0 * s) * r;
    const double roll_dot = bank_ * (2.0 * std::cos(2.0 * s) * sd * r + std::sin(2.0 * s) * r_dot);
    const double pitch = pitch_ * std::sin(3.0 * s) * r;
    const double pitch_dot =
        pitch_ * (3.0 * std::cos(3.0 * s) * sd * r + std::sin(3.0 * s) * r_dot);
    out.q_world_body = quatFromDcm(dcmFromEuler({roll, pitch, yaw}));
    // Body rate from Z-Y-X Euler rates.
    const double sr = std::sin(roll), cr = std::cos(roll);
    const double sp = std::sin(pitch), cp = std::cos(pitch);
    out.omega_body_rad_s = {roll_dot - yaw_dot * sp, pitch_dot * cr + yaw_dot * sr * cp,
                            -pitch_dot * sr + yaw_dot * cr * cp};
    return out;
  }

 private:
  // s(t) with rest, smooth ramp up, cruise at omega, smooth ramp down, rest.
  PathParam param(double t) const {
    PathParam p;
    const double two_pi = 2.0 * kPi;
    const double s_ramp = 0.5 * omega_ * ramp_;  // s gained over one ramp
    double tau = t - rest_;
    if (tau <= 0.0)
      return p;
    if (tau < ramp_) {
      const double u = tau / ramp_;
      p.s_dot = omega_ * (u - std::sin(two_pi * u) / two_pi);
      p.s_ddot = omega_ / ramp_ * (1.0 - std::cos(two_pi * u));
      p.s = omega_ * ramp_ * (0.5 * u * u + (std::cos(two_pi * u) - 1.0) / (two_pi * two_pi));
      return p;
    }
    tau -= ramp_;
    if (tau < cruise_) {
      p.s_dot = omega_;
      p.s = s_ramp + omega_ * tau;
      return p;
    }
    tau -= cruise_;
    const double s_c = s_ramp + omega_ * cruise_;
    if (tau < ramp_) {
      const double u = tau / ramp_;
      p.s_dot = omega_ * (1.0 - (u - std::sin(two_pi * u) / two_pi));
      p.s_ddot = -omega_ / ramp_ * (1.0 - std::cos(two_pi * u));
      p.s = s_c +
            omega_ * ramp_ * (u - (0.5 * u * u + (std::cos(two_pi * u) - 1.0) / (two_pi * two_pi)));
      return p;
    }
    p.s = s_c + s_ramp;
    return p;
  }

  double a_, h_, bank_, pitch_, omega_, rest_, ramp_, turn_;
  double cruise_ = 0.0;
};

}  // namespace

std::unique_ptr<Motion> makeFigureEightMotion(const ScenarioConfig& cfg) {
  return std::make_unique<FigureEightMotion>(cfg);
}

}  // namespace sins::sim
