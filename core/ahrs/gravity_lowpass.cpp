#include "core/ahrs/gravity_lowpass.hpp"

#include <cmath>

namespace sins::ahrs {

void ButterworthLowPass3::setStep(double dt) {
  dt_s = dt;
  if (!(tau_s > 0.0)) {
    b0 = 1.0;
    b1 = b2 = a1 = a2 = 0.0;  // pass-through
    return;
  }
  const double fc = std::sqrt(2.0) / (2.0 * 3.14159265358979323846 * tau_s);
  const double c = std::tan(3.14159265358979323846 * fc * dt);
  const double d = c * c + std::sqrt(2.0) * c + 1.0;
  b0 = c * c / d;
  b1 = 2.0 * b0;
  b2 = b0;
  a1 = 2.0 * (c * c - 1.0) / d;
  a2 = (1.0 - std::sqrt(2.0) * c + c * c) / d;
}

void ButterworthLowPass3::reset(const Eigen::Vector3d& x) {
  y = x;
  // Steady state of the transposed direct form II at input x (unit DC gain).
  s1 = (b2 - a2) * x;
  s0 = (b1 - a1) * x + s1;
  if (dt_s == 0.0) {
    s0 = x;  // coefficients still unknown: first update sets them and keeps y = x
    s1.setZero();
  }
}

const Eigen::Vector3d& ButterworthLowPass3::update(const Eigen::Vector3d& x, double dt) {
  if (dt_s == 0.0 || std::abs(dt - dt_s) > 0.01 * dt_s) {
    const bool first = dt_s == 0.0;
    setStep(dt);
    if (first) {  // settle at the reset value with the real coefficients
      const Eigen::Vector3d y0 = y;
      reset(y0);
    }
  }
  y = b0 * x + s0;
  s0 = b1 * x - a1 * y + s1;
  s1 = b2 * x - a2 * y;
  return y;
}

void GravityLowPass::reset(const Quat& q_nav_body, const Eigen::Vector3d& acc_body, double tau_s) {
  initialised = true;
  q_inertial_body = q_nav_body;
  acc_lp_inertial = ButterworthLowPass3{};
  acc_lp_inertial.tau_s = tau_s;
  acc_lp_inertial.reset(q_nav_body * acc_body);
}

void GravityLowPass::propagate(const Quat& dq) {
  q_inertial_body = (q_inertial_body * dq).normalized();
}

void GravityLowPass::filter(const Eigen::Vector3d& acc_body, double dt) {
  if (dt > 0.0)
    acc_lp_inertial.update(q_inertial_body * acc_body, dt);
}

Eigen::Vector3d GravityLowPass::accBody() const {
  return q_inertial_body.conjugate() * acc_lp_inertial.y;
}

}  // namespace sins::ahrs
