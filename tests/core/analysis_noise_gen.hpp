#pragma once
// Synthetic rate noise with known Allan deviation, for the analysis tests (fixed seeds).
//   white rate noise N (units/sqrt(s)):   sigma_ADEV(tau) = N / sqrt(tau)
//   rate random walk K (units/s/sqrt(s)): sigma_ADEV(tau) = K sqrt(tau / 3)
//   first-order Gauss-Markov bias (std s, correlation time T): peaks at 0.6174 s near tau = 1.89 T
#include <cmath>
#include <random>
#include <vector>

namespace sins::analysis::testing {

/// Peak of the Allan deviation of a first-order Gauss-Markov process, per unit process std.
inline constexpr double kGaussMarkovAdevPeak = 0.6174;

struct NoiseModel {
  double white_per_sqrt_s = 0.0;          ///< N
  double random_walk_per_s_sqrt_s = 0.0;  ///< K
  double markov_std = 0.0;                ///< s
  double markov_correlation_s = 1.0;      ///< T
  double offset = 0.0;                    ///< constant bias
};

/// Markov std whose Allan peak equals the flicker floor 0.664 B of bias instability B.
inline double markovStdForBiasInstability(double bias_instability) {
  return 0.664 * bias_instability / kGaussMarkovAdevPeak;
}

inline std::vector<double> generateRate(const NoiseModel& model, std::size_t count, double period_s,
                                        unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double white_std = model.white_per_sqrt_s / std::sqrt(period_s);
  const double walk_step = model.random_walk_per_s_sqrt_s * std::sqrt(period_s);
  const double phi = std::exp(-period_s / model.markov_correlation_s);
  const double markov_drive = model.markov_std * std::sqrt(1.0 - phi * phi);
  double walk = 0.0;
  double markov = model.markov_std * gauss(rng);  // start in the stationary distribution
  std::vector<double> x(count);
  for (std::size_t k = 0; k < count; ++k) {
    x[k] = model.offset + white_std * gauss(rng) + walk + markov;
    walk += walk_step * gauss(rng);
    markov = phi * markov + markov_drive * gauss(rng);
  }
  return x;
}

}  // namespace sins::analysis::testing
