#pragma once
// Gravity seen through a low-pass in an almost-inertial frame (the idea of dlaidig/vqf's
// inclination correction). The accelerometer measures gravity plus the body's acceleration; a
// hand-held or vehicle-borne body's acceleration integrates to a bounded velocity, so its mean
// over a few seconds is small, while gravity is constant in an inertial frame. Rotating each
// sample into a frame propagated by the gyro alone ("I", no filter corrections, so the filter
// never sees its own output) and low-passing it there averages the motion out without the lag a
// body-frame low-pass would have during rotations. Rotated back with the current gyro attitude,
// it is a "virtual accelerometer" in the body frame that the estimators observe instead of the
// raw sample.
#include <Eigen/Core>

#include "core/math/rotation.hpp"

namespace sins::ahrs {

/// Second-order Butterworth low-pass, vector input, coefficients for a time constant tau (the
/// cut-off of vqf: fc = sqrt(2) / (2 pi tau)), recomputed only when the step changes by > 1 %.
struct ButterworthLowPass3 {
  double tau_s = 3.0;
  double dt_s = 0.0;  ///< step the coefficients are for (0: none yet)
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
  Eigen::Vector3d s0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d y = Eigen::Vector3d::Zero();

  /// Starts in steady state at x (the output is x until the input changes).
  void reset(const Eigen::Vector3d& x);
  const Eigen::Vector3d& update(const Eigen::Vector3d& x, double dt_s);

 private:
  void setStep(double dt_s);
};

struct GravityLowPass {
  bool initialised = false;
  Quat q_inertial_body = Quat::Identity();  ///< gyro-only attitude (the "I" frame)
  ButterworthLowPass3 acc_lp_inertial;      ///< low-passed specific force in the I frame, m/s^2

  /// Starts with I = nav at q_nav_body and the low-pass settled at acc_body (e.g. the alignment's
  /// mean specific force).
  void reset(const Quat& q_nav_body, const Eigen::Vector3d& acc_body_m_s2, double tau_s);
  /// Propagates I by one step's rotation dq = exp(omega dt / 2) of the bias-free rate.
  void propagate(const Quat& dq);
  /// Filters one specific-force sample (after propagate for the same step).
  void filter(const Eigen::Vector3d& acc_body_m_s2, double dt_s);
  /// The low-passed specific force in the body frame now, m/s^2.
  Eigen::Vector3d accBody() const;
};

}  // namespace sins::ahrs
