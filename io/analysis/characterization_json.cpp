#include "io/analysis/characterization_json.hpp"

#include <QJsonArray>

#include <cmath>

namespace sins::io {
namespace {

using analysis::Characterization;

QJsonValue number(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonArray vector3(const Eigen::Vector3d& v) {
  return QJsonArray{number(v.x()), number(v.y()), number(v.z())};
}

QJsonArray matrix3(const Eigen::Matrix3d& m) {
  QJsonArray rows;
  for (int r = 0; r < 3; ++r)
    rows.append(vector3(m.row(r).transpose()));
  return rows;
}

QJsonObject triad(const analysis::TriadStatistics& t, const QString& unit) {
  return QJsonObject{
      {QStringLiteral("unit"), unit},
      {QStringLiteral("mean"), vector3(t.mean)},
      {QStringLiteral("std"), vector3(t.std)},
      {QStringLiteral("noise_density_per_sqrt_hz"), vector3(t.noise_density_per_sqrt_hz)},
      {QStringLiteral("covariance"), matrix3(t.covariance)},
  };
}

QJsonObject coefficient(const analysis::NoiseCoefficient& k, double display_scale,
                        const QString& si_unit, const QString& display_unit) {
  return QJsonObject{
      {QStringLiteral("valid"), k.valid},
      {QStringLiteral("value_si"), number(k.value)},
      {QStringLiteral("unit_si"), si_unit},
      {QStringLiteral("value"), number(k.value * display_scale)},
      {QStringLiteral("unit"), display_unit},
      {QStringLiteral("tau_s"), number(k.tau_s)},
      {QStringLiteral("points_used"), static_cast<qint64>(k.points_used)},
      {QStringLiteral("fit_tau_from_s"), number(k.tau_from_s)},
      {QStringLiteral("fit_tau_to_s"), number(k.tau_to_s)},
      {QStringLiteral("note"), QString::fromStdString(k.note)},
  };
}

// B = floor / 0.664 (IEEE), plus the floor itself (what datasheets call in-run bias stability).
QJsonObject biasCoefficient(const analysis::NoiseCoefficient& k, double display_scale,
                            const QString& si_unit, const QString& display_unit) {
  QJsonObject o = coefficient(k, display_scale, si_unit, display_unit);
  o[QStringLiteral("allan_floor")] =
      number(k.value * analysis::kBiasInstabilityFactor * display_scale);
  o[QStringLiteral("ieee_b")] = number(k.value * display_scale);
  o[QStringLiteral("definition")] = QStringLiteral(
      "value = ieee_b = allan_floor / 0.664 (IEEE Std 952 coefficient B); allan_floor = the Allan "
      "deviation minimum at tau_s (what datasheets call in-run bias stability)");
  return o;
}

QJsonObject axisJson(const analysis::AxisCharacterization& a) {
  QJsonArray tau, adev, low, high;
  for (const analysis::AllanPoint& p : a.allan.points) {
    tau.append(p.tau_s);
    adev.append(p.adev);
    low.append(p.adev_low);
    high.append(p.adev_high);
  }
  const double deg_h = kRadToDeg * analysis::kSecondsPerHour;
  const double ug = 1e6 / kStandardGravity_m_s2;
  QJsonObject o{
      {QStringLiteral("name"), QString::fromStdString(a.name)},
      {QStringLiteral("unit"), a.gyro ? QStringLiteral("rad/s") : QStringLiteral("m/s^2")},
      {QStringLiteral("tau_s"), tau},
      {QStringLiteral("adev"), adev},
      {QStringLiteral("adev_low"), low},
      {QStringLiteral("adev_high"), high},
  };
  if (a.gyro) {
    o[QStringLiteral("angle_random_walk")] =
        coefficient(a.noise.white, kRadToDeg * 60.0, "rad/sqrt(s)", "deg/sqrt(h)");
    o[QStringLiteral("bias_instability")] =
        biasCoefficient(a.noise.bias_instability, deg_h, "rad/s", "deg/h");
    o[QStringLiteral("rate_random_walk")] =
        coefficient(a.noise.rate_random_walk, deg_h * 60.0, "rad/s/sqrt(s)", "deg/h/sqrt(h)");
  } else {
    o[QStringLiteral("velocity_random_walk")] =
        coefficient(a.noise.white, 60.0, "m/s/sqrt(s)", "m/s/sqrt(h)");
    o[QStringLiteral("bias_instability")] =
        biasCoefficient(a.noise.bias_instability, ug, "m/s^2", "ug");
    o[QStringLiteral("acceleration_random_walk")] =
        coefficient(a.noise.rate_random_walk, ug * 60.0, "m/s^2/sqrt(s)", "ug/sqrt(h)");
  }
  return o;
}

QJsonObject tuningJson(const analysis::NoiseTuning& t) {
  return QJsonObject{
      {"sample_rate_hz", number(t.sample_rate_hz)},
      {"duration_s", number(t.duration_s)},
      {"gyro_bias_rad_s", vector3(t.gyro_bias_rad_s)},
      {"gyro_variance_rad2_s2", vector3(t.gyro_variance_rad2_s2)},
      {"gyro_noise_density_rad_s_sqrt_hz", number(t.gyro_noise_density_rad_s_sqrt_hz)},
      {"gyro_arw_rad_sqrt_s", number(t.gyro_arw_rad_sqrt_s)},
      {"gyro_bias_instability_rad_s", number(t.gyro_bias_instability_rad_s)},
      {"gyro_bias_instability_tau_s", number(t.gyro_bias_instability_tau_s)},
      {"gyro_rate_random_walk_rad_s_sqrt_s", number(t.gyro_rate_random_walk_rad_s_sqrt_s)},
      {"gyro_bias_walk_rad_s_sqrt_s", number(t.gyro_bias_walk_rad_s_sqrt_s)},
      {"acc_mean_m_s2", vector3(t.acc_mean_m_s2)},
      {"acc_variance_m2_s4", vector3(t.acc_variance_m2_s4)},
      {"acc_noise_density_m_s2_sqrt_hz", number(t.acc_noise_density_m_s2_sqrt_hz)},
      {"acc_vrw_m_s_sqrt_s", number(t.acc_vrw_m_s_sqrt_s)},
      {"acc_bias_instability_m_s2", number(t.acc_bias_instability_m_s2)},
      {"acc_bias_instability_tau_s", number(t.acc_bias_instability_tau_s)},
      {"acc_random_walk_m_s2_sqrt_s", number(t.acc_random_walk_m_s2_sqrt_s)},
      {"acc_bias_walk_m_s2_sqrt_s", number(t.acc_bias_walk_m_s2_sqrt_s)},
  };
}

}  // namespace

QJsonObject characterizationJson(const Characterization& c, const CharacterizationInput& in) {
  const analysis::StaticAnalysis& s = c.static_analysis;
  QJsonObject temperature;
  if (s.temperature.present) {
    temperature = QJsonObject{{"mean_c", s.temperature.mean_c},
                              {"min_c", s.temperature.min_c},
                              {"max_c", s.temperature.max_c}};
  }
  QJsonObject stat{
      {"samples_used", static_cast<qint64>(s.samples_used)},
      {"rejected_non_finite", static_cast<qint64>(s.rejected_non_finite)},
      {"timestamp_gaps", static_cast<qint64>(s.timestamp_gaps)},
      {"timestamp_backsteps", static_cast<qint64>(s.timestamp_backsteps)},
      {"sample_rate_hz", s.sample_rate_hz},
      {"duration_s", s.duration_s},
      {"gyro", triad(s.gyro, "rad/s")},
      {"acc", triad(s.acc, "m/s^2")},
      {"acc_norm_mean_m_s2", s.acc_norm_mean_m_s2},
      {"temperature", s.temperature.present ? QJsonValue(temperature) : QJsonValue()},
      {"r0_q0",
       QJsonObject{{"note", "article EKF: R0 = Q0 = AC RMS^2 per sample at sample_rate_hz"},
                   {"gyro_rad2_s2", vector3(s.r0_gyro_rad2_s2())},
                   {"acc_m2_s4", vector3(s.r0_acc_m2_s4())}}},
  };
  QJsonArray axes;
  for (const analysis::AxisCharacterization& a : c.axes)
    axes.append(axisJson(a));
  QJsonArray table;
  for (const analysis::DatasheetRow& r : c.datasheet) {
    table.append(
        QJsonObject{{"quantity", QString::fromStdString(r.quantity)},
                    {"unit", QString::fromStdString(r.unit)},
                    {"axes", QJsonArray{number(r.axes[0]), number(r.axes[1]), number(r.axes[2])}},
                    {"measured", number(r.measured)},
                    {"datasheet", r.datasheet},
                    {"ratio", number(r.ratio)},
                    {"note", QString::fromStdString(r.note)}});
  }
  QJsonArray warnings;
  if (in.bad_rows > 0) {
    warnings.append(QStringLiteral("%1 malformed CSV rows skipped (first on line %2)")
                        .arg(in.bad_rows)
                        .arg(in.first_bad_line));
  }
  for (const std::string& w : c.warnings)
    warnings.append(QString::fromStdString(w));
  return QJsonObject{
      {"input", in.path},
      {"csv_rows", in.rows},
      {"csv_bad_rows", in.bad_rows},
      {"static", stat},
      {"allan",
       QJsonObject{{"method", "overlapping Allan deviation, ~10 log-spaced tau per decade"},
                   {"confidence", "one-sigma band adev * (1 -/+ 1/sqrt(2 (N/m - 1)))"},
                   {"axes", axes}}},
      {"datasheet_comparison", table},
      {"tuning", tuningJson(c.tuning)},
      {"warnings", warnings},
  };
}

}  // namespace sins::io
