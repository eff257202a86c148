#pragma once
// Synthetic magnetometer clouds with known hard and soft iron for the calibration tests:
// m_raw = A m_true + b + noise with A = W_true^-1, W_true symmetric positive definite.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

namespace sins::calib::test {

struct CloudTruth {
  Eigen::Matrix3d W = Eigen::Matrix3d::Identity();  ///< true soft iron (m_cal = W (m_raw - b))
  Eigen::Vector3d b_uT = Eigen::Vector3d::Zero();   ///< true hard iron
  double field_uT = 50.0;
};

/// The worst case: +-30 % scale, 0.1 off-diagonals, hard iron up to 60 uT.
inline CloudTruth harshTruth() {
  CloudTruth t;
  t.W << 1.30, 0.10, -0.10,  //
      0.10, 0.70, 0.10,      //
      -0.10, 0.10, 1.00;
  t.b_uT = Eigen::Vector3d(60.0, -45.0, 30.0);
  t.field_uT = 50.0;
  return t;
}

inline Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(g(rng), g(rng), g(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

/// Raw point for a true field direction u (unit, sensor frame).
inline Eigen::Vector3d rawPoint(const CloudTruth& t, const Eigen::Vector3d& u, double noise_uT,
                                std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, noise_uT);
  const Eigen::Vector3d m_true = t.field_uT * u;
  return t.W.ldlt().solve(m_true) + t.b_uT + Eigen::Vector3d(g(rng), g(rng), g(rng));
}

/// n points with uniformly random true directions (full coverage).
inline std::vector<Eigen::Vector3d> sphereCloud(const CloudTruth& t, int n, double noise_uT,
                                                unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    pts.push_back(rawPoint(t, randomUnit(rng), noise_uT, rng));
  }
  return pts;
}

/// n points whose true directions lie within cap_deg of +Z (partial coverage).
inline std::vector<Eigen::Vector3d> capCloud(const CloudTruth& t, int n, double cap_deg,
                                             double noise_uT, unsigned seed) {
  std::mt19937 rng(seed);
  const double min_z = std::cos(cap_deg * 3.14159265358979323846 / 180.0);
  std::vector<Eigen::Vector3d> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Eigen::Vector3d u = randomUnit(rng);
    if (u.z() >= min_z) {
      pts.push_back(rawPoint(t, u, noise_uT, rng));
    }
  }
  return pts;
}

inline double relativeFrobenius(const Eigen::Matrix3d& a, const Eigen::Matrix3d& truth) {
  return (a - truth).norm() / truth.norm();
}

}  // namespace sins::calib::test
