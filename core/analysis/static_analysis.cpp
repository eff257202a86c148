#include "core/analysis/static_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sins::analysis {
namespace {

bool finiteSample(const ImuSample& s) {
  return std::isfinite(s.t_s) && s.gyro_body_rad_s.allFinite() && s.acc_body_m_s2.allFinite();
}

// Two passes (mean, then deviations) so a large bias does not cost precision.
TriadStatistics triadStatistics(const std::vector<const ImuSample*>& used, bool gyro,
                                double sample_rate_hz) {
  auto value = [gyro](const ImuSample* s) -> const Eigen::Vector3d& {
    return gyro ? s->gyro_body_rad_s : s->acc_body_m_s2;
  };
  TriadStatistics t;
  for (const ImuSample* s : used)
    t.mean += value(s);
  t.mean /= static_cast<double>(used.size());
  for (const ImuSample* s : used) {
    const Eigen::Vector3d d = value(s) - t.mean;
    t.covariance += d * d.transpose();
  }
  t.covariance /= static_cast<double>(used.size() - 1);
  t.covariance = 0.5 * (t.covariance + t.covariance.transpose()).eval();
  t.std = t.covariance.diagonal().cwiseSqrt();
  t.noise_density_per_sqrt_hz = t.std * std::sqrt(2.0 / sample_rate_hz);
  return t;
}

}  // namespace

StaticAnalysis analyzeStatic(std::span<const ImuSample> samples) {
  StaticAnalysis a;
  std::vector<const ImuSample*> used;
  used.reserve(samples.size());
  for (const ImuSample& s : samples) {
    if (finiteSample(s))
      used.push_back(&s);
    else
      ++a.rejected_non_finite;
  }
  a.samples_used = used.size();
  if (used.size() < 10) {
    a.error =
        "need at least 10 finite samples for a static analysis, got " + std::to_string(used.size());
    return a;
  }

  std::vector<double> dt;
  dt.reserve(used.size() - 1);
  for (std::size_t i = 1; i < used.size(); ++i)
    dt.push_back(used[i]->t_s - used[i - 1]->t_s);
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  a.sample_period_s = sorted[sorted.size() / 2];
  if (!(a.sample_period_s > 0.0)) {
    a.error = "timestamps do not increase (median time step is not positive)";
    return a;
  }
  for (double d : dt) {
    if (d <= 0.0)
      ++a.timestamp_backsteps;
    else if (d > 1.5 * a.sample_period_s)
      ++a.timestamp_gaps;
  }
  a.sample_rate_hz = 1.0 / a.sample_period_s;
  a.duration_s = used.back()->t_s - used.front()->t_s;

  a.gyro = triadStatistics(used, true, a.sample_rate_hz);
  a.acc = triadStatistics(used, false, a.sample_rate_hz);
  a.acc_norm_mean_m_s2 = a.acc.mean.norm();

  TemperatureStatistics& temp = a.temperature;
  double sum = 0.0;
  for (const ImuSample* s : used) {
    if (!std::isfinite(s->temperature_c))
      continue;
    if (temp.samples == 0) {
      temp.min_c = temp.max_c = s->temperature_c;
    } else {
      temp.min_c = std::min(temp.min_c, s->temperature_c);
      temp.max_c = std::max(temp.max_c, s->temperature_c);
    }
    sum += s->temperature_c;
    ++temp.samples;
  }
  temp.present = temp.samples > 0;
  if (temp.present)
    temp.mean_c = sum / static_cast<double>(temp.samples);
  a.ok = true;
  return a;
}

}  // namespace sins::analysis
