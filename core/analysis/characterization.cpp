#include "core/analysis/characterization.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace sins::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// RMS over the axes where `valid`, NaN if none.
double rmsOfValid(const std::array<double, 3>& v) {
  double sum = 0.0;
  int n = 0;
  for (double x : v) {
    if (std::isfinite(x)) {
      sum += x * x;
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / n) : kNaN;
}

std::string formatTau(double tau_s) {
  char text[48];
  std::snprintf(text, sizeof text, "tau %.3g s", tau_s);
  return text;
}

template <typename Pick, typename Convert>
DatasheetRow makeRow(const Characterization& c, int first_axis, std::string quantity,
                     std::string unit, double datasheet, Pick pick, Convert convert) {
  DatasheetRow row;
  row.quantity = std::move(quantity);
  row.unit = std::move(unit);
  row.datasheet = datasheet;
  std::string taus;
  for (int i = 0; i < 3; ++i) {
    const NoiseCoefficient& k = pick(c.axes[static_cast<std::size_t>(first_axis + i)].noise);
    row.axes[static_cast<std::size_t>(i)] = k.valid ? convert(k.value) : kNaN;
    if (k.valid && k.tau_s != 1.0 && k.tau_s != 3.0)
      taus += (taus.empty() ? "" : ", ") + formatTau(k.tau_s);
    else if (!k.valid && row.note.empty())
      row.note = k.note;
  }
  row.measured = rmsOfValid(row.axes);
  row.ratio = row.measured / datasheet;
  if (!taus.empty())
    row.note = taus;
  return row;
}

// RMS over the axes of the valid coefficients (in SI); NaN if none is valid.
double combined(const Characterization& c, int first_axis,
                const NoiseCoefficient& (*pick)(const NoiseReadOff&)) {
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i) {
    const NoiseCoefficient& k = pick(c.axes[static_cast<std::size_t>(first_axis + i)].noise);
    v[static_cast<std::size_t>(i)] = k.valid ? k.value : kNaN;
  }
  return rmsOfValid(v);
}

const NoiseCoefficient& whiteOf(const NoiseReadOff& r) {
  return r.white;
}
const NoiseCoefficient& biasOf(const NoiseReadOff& r) {
  return r.bias_instability;
}
const NoiseCoefficient& walkOf(const NoiseReadOff& r) {
  return r.rate_random_walk;
}

double meanTau(const Characterization& c, int first_axis) {
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const NoiseCoefficient& k =
        c.axes[static_cast<std::size_t>(first_axis + i)].noise.bias_instability;
    if (k.valid) {
      sum += std::log(k.tau_s);
      ++n;
    }
  }
  return n > 0 ? std::exp(sum / n) : kNaN;
}

NoiseTuning makeTuning(const Characterization& c) {
  const StaticAnalysis& s = c.static_analysis;
  NoiseTuning t;
  t.sample_rate_hz = s.sample_rate_hz;
  t.duration_s = s.duration_s;
  auto rms3 = [](const Eigen::Vector3d& v) { return std::sqrt(v.squaredNorm() / 3.0); };

  t.gyro_bias_rad_s = s.gyro.mean;
  t.gyro_variance_rad2_s2 = s.r0_gyro_rad2_s2();
  const double gyro_n = combined(c, 0, whiteOf);
  t.gyro_arw_rad_sqrt_s =
      std::isfinite(gyro_n) ? gyro_n : rms3(s.gyro.noise_density_per_sqrt_hz) / std::sqrt(2.0);
  t.gyro_noise_density_rad_s_sqrt_hz = t.gyro_arw_rad_sqrt_s * std::sqrt(2.0);
  const double gyro_b = combined(c, 0, biasOf);
  t.gyro_bias_instability_rad_s = std::isfinite(gyro_b) ? gyro_b : 0.0;
  t.gyro_bias_instability_tau_s = std::isfinite(gyro_b) ? meanTau(c, 0) : 0.0;
  t.gyro_rate_random_walk_rad_s_sqrt_s = combined(c, 0, walkOf);
  t.gyro_bias_walk_rad_s_sqrt_s =
      std::isfinite(t.gyro_rate_random_walk_rad_s_sqrt_s) ? t.gyro_rate_random_walk_rad_s_sqrt_s
      : t.gyro_bias_instability_tau_s > 0.0
          ? t.gyro_bias_instability_rad_s / std::sqrt(t.gyro_bias_instability_tau_s)
          : 0.0;

  t.acc_mean_m_s2 = s.acc.mean;
  t.acc_variance_m2_s4 = s.r0_acc_m2_s4();
  const double acc_n = combined(c, 3, whiteOf);
  t.acc_vrw_m_s_sqrt_s =
      std::isfinite(acc_n) ? acc_n : rms3(s.acc.noise_density_per_sqrt_hz) / std::sqrt(2.0);
  t.acc_noise_density_m_s2_sqrt_hz = t.acc_vrw_m_s_sqrt_s * std::sqrt(2.0);
  const double acc_b = combined(c, 3, biasOf);
  t.acc_bias_instability_m_s2 = std::isfinite(acc_b) ? acc_b : 0.0;
  t.acc_bias_instability_tau_s = std::isfinite(acc_b) ? meanTau(c, 3) : 0.0;
  t.acc_random_walk_m_s2_sqrt_s = combined(c, 3, walkOf);
  t.acc_bias_walk_m_s2_sqrt_s =
      std::isfinite(t.acc_random_walk_m_s2_sqrt_s) ? t.acc_random_walk_m_s2_sqrt_s
      : t.acc_bias_instability_tau_s > 0.0
          ? t.acc_bias_instability_m_s2 / std::sqrt(t.acc_bias_instability_tau_s)
          : 0.0;
  return t;
}

std::vector<DatasheetRow> datasheetTable(const Characterization& c) {
  using D = Adis16470Datasheet;
  std::vector<DatasheetRow> rows;
  rows.push_back(makeRow(c, 0, "gyro angle random walk", "deg/sqrt(h)", D::kGyroArw_deg_sqrt_h,
                         whiteOf, toDegPerSqrtHour));
  rows.push_back(makeRow(c, 0, "gyro rate noise density", "deg/s/sqrt(Hz)",
                         D::kGyroNoiseDensity_deg_s_sqrt_hz, whiteOf,
                         [](double n) { return n * std::sqrt(2.0) * kRadToDeg; }));
  // Datasheets quote in-run bias stability as the Allan floor itself (no 1/0.664).
  rows.push_back(makeRow(c, 0, "gyro in-run bias stability (Allan floor)", "deg/h",
                         D::kGyroBiasStability_deg_h, biasOf,
                         [](double b) { return toDegPerHour(b * kBiasInstabilityFactor); }));
  // The IEEE Std 952 coefficient B = floor / 0.664, against the datasheet floor / 0.664.
  rows.push_back(makeRow(c, 0, "gyro bias instability B (IEEE 952: floor / 0.664)", "deg/h",
                         D::kGyroBiasStability_deg_h / kBiasInstabilityFactor, biasOf,
                         toDegPerHour));
  rows.push_back(makeRow(c, 3, "accel velocity random walk", "m/s/sqrt(h)", D::kAccVrw_m_s_sqrt_h,
                         whiteOf, toMetresPerSecondPerSqrtHour));
  rows.push_back(makeRow(c, 3, "accel in-run bias stability (Allan floor)", "ug",
                         D::kAccBiasStability_ug, biasOf,
                         [](double b) { return toMicroG(b * kBiasInstabilityFactor); }));
  rows.push_back(makeRow(c, 3, "accel bias instability B (IEEE 952: floor / 0.664)", "ug",
                         D::kAccBiasStability_ug / kBiasInstabilityFactor, biasOf, toMicroG));
  return rows;
}

}  // namespace

Characterization characterize(std::span<const ImuSample> samples,
                              const CharacterizationOptions& options) {
  Characterization c;
  c.static_analysis = analyzeStatic(samples);
  if (!c.static_analysis.ok) {
    c.error = c.static_analysis.error;
    return c;
  }
  const StaticAnalysis& s = c.static_analysis;
  if (s.rejected_non_finite > 0)
    c.warnings.push_back(std::to_string(s.rejected_non_finite) +
                         " samples with NaN/Inf values were dropped");
  if (s.timestamp_gaps > 0 || s.timestamp_backsteps > 0)
    c.warnings.push_back(std::to_string(s.timestamp_gaps) + " timestamp gaps and " +
                         std::to_string(s.timestamp_backsteps) +
                         " backward steps: the Allan deviation assumes uniform sampling");

  std::vector<double> series;
  series.reserve(samples.size());
  for (int axis = 0; axis < kAxisCount; ++axis) {
    AxisCharacterization& a = c.axes[static_cast<std::size_t>(axis)];
    a.name = kAxisNames[static_cast<std::size_t>(axis)];
    a.gyro = axis < 3;
    series.clear();
    for (const ImuSample& sample : samples) {
      if (!std::isfinite(sample.t_s) || !sample.gyro_body_rad_s.allFinite() ||
          !sample.acc_body_m_s2.allFinite())
        continue;
      series.push_back(a.gyro ? sample.gyro_body_rad_s[axis] : sample.acc_body_m_s2[axis - 3]);
    }
    AllanOptions allan = options.allan;
    if (options.allan.progress) {
      allan.progress = [&options, axis](double f) {
        return options.allan.progress((axis + f) / kAxisCount);
      };
    }
    a.allan = overlappingAllanDeviation(series, s.sample_period_s, allan);
    if (a.allan.cancelled) {
      c.cancelled = true;
      c.error = "stopped by the user";
      return c;
    }
    if (!a.allan.ok) {
      c.error = "axis " + a.name + ": " + a.allan.error;
      return c;
    }
    a.noise = readOffNoise(a.allan, options.read_off);
  }
  c.tuning = makeTuning(c);
  c.datasheet = datasheetTable(c);
  c.ok = true;
  return c;
}

}  // namespace sins::analysis
