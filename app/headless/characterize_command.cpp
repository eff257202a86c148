// `sins-studio --headless characterize`: IMU characterisation of a static capture.
// Reads the project CSV (t,gx,gy,gz,ax,ay,az,mx,my,mz in SI; magnetometer fields may be empty)
// with a small reader of its own until the io/wire CSV importer is on main; writes the results
// as JSON, optionally the Allan plot as SVG (no QtGui here, so no PNG) and the tuning file.
#include "app/headless/characterize_command.hpp"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "app/headless/headless.hpp"
#include "core/analysis/allan_svg.hpp"
#include "core/analysis/characterization.hpp"
#include "core/analysis/noise_tuning.hpp"

namespace sins::headless {
namespace {

using analysis::Characterization;

constexpr std::array<const char*, 10> kColumns = {"t",  "gx", "gy", "gz", "ax",
                                                  "ay", "az", "mx", "my", "mz"};

struct CsvRead {
  bool ok = false;
  std::string error;
  std::vector<ImuSample> samples;
  std::size_t bad_rows = 0;  ///< rows skipped: wrong field count or unparsable number
  std::size_t first_bad_line = 0;
};

// Parses one field; empty means "absent" (allowed only for the magnetometer columns).
bool parseField(std::string_view field, double& value) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t'))
    field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r'))
    field.remove_suffix(1);
  if (field.empty())
    return false;
  if (field.front() == '+')
    field.remove_prefix(1);
  const auto r = std::from_chars(field.data(), field.data() + field.size(), value);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

CsvRead readProjectCsv(const std::string& path) {
  CsvRead read;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    read.error = "cannot open '" + path + "'";
    return read;
  }
  std::string line;
  if (!std::getline(in, line)) {
    read.error = "'" + path + "' is empty";
    return read;
  }
  std::string header;
  for (char ch : line) {
    if (ch != ' ' && ch != '\r' && ch != '\t')
      header += ch;
  }
  std::string expected;
  for (const char* c : kColumns)
    expected += (expected.empty() ? "" : ",") + std::string(c);
  if (header != expected) {
    read.error = "line 1: expected the header '" + expected + "'";
    return read;
  }
  std::size_t line_number = 1;
  std::vector<std::string_view> fields;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r")
      continue;
    fields.clear();
    std::size_t start = 0;
    for (;;) {
      const auto comma = line.find(',', start);
      fields.emplace_back(line.data() + start,
                          (comma == std::string::npos ? line.size() : comma) - start);
      if (comma == std::string::npos)
        break;
      start = comma + 1;
    }
    std::array<double, 7> v{};
    bool good = fields.size() == kColumns.size();
    for (std::size_t i = 0; good && i < v.size(); ++i)
      good = parseField(fields[i], v[i]);
    if (!good) {
      if (read.bad_rows++ == 0)
        read.first_bad_line = line_number;
      continue;
    }
    ImuSample s;
    s.t_s = v[0];
    s.gyro_body_rad_s = {v[1], v[2], v[3]};
    s.acc_body_m_s2 = {v[4], v[5], v[6]};
    s.temperature_c = std::numeric_limits<double>::quiet_NaN();  // not in the project CSV
    read.samples.push_back(s);
  }
  read.ok = true;
  return read;
}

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
  o[QStringLiteral("definition")] = QStringLiteral("value = allan_floor / 0.664 (IEEE Std 952)");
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

QJsonObject resultJson(const QString& input, const CsvRead& csv, const Characterization& c) {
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
  if (csv.bad_rows > 0) {
    warnings.append(QStringLiteral("%1 malformed CSV rows skipped (first on line %2)")
                        .arg(csv.bad_rows)
                        .arg(csv.first_bad_line));
  }
  for (const std::string& w : c.warnings)
    warnings.append(QString::fromStdString(w));
  return QJsonObject{
      {"input", input},
      {"csv_rows", static_cast<qint64>(csv.samples.size())},
      {"csv_bad_rows", static_cast<qint64>(csv.bad_rows)},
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

bool saveAtomically(const QString& path, const QByteArray& bytes, QString& error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    error = QStringLiteral("cannot write '%1': %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

void printTable(const Characterization& c) {
  QTextStream out(stdout);
  out << QStringLiteral("%1 %2 %3 %4\n")
             .arg(QStringLiteral("this unit vs ADIS16470 datasheet"), -52)
             .arg(QStringLiteral("measured"), 11)
             .arg(QStringLiteral("datasheet"), 10)
             .arg(QStringLiteral("ratio"), 7);
  for (const analysis::DatasheetRow& r : c.datasheet) {
    const QString name =
        QString::fromStdString(r.quantity) + " (" + QString::fromStdString(r.unit) + ")";
    out << QStringLiteral("%1 %2 %3 %4  %5\n")
               .arg(name, -52)
               .arg(std::isfinite(r.measured) ? QString::number(r.measured, 'g', 4)
                                              : QStringLiteral("n/a"),
                    11)
               .arg(QString::number(r.datasheet, 'g', 4), 10)
               .arg(std::isfinite(r.ratio) ? QString::number(r.ratio, 'f', 2)
                                           : QStringLiteral("n/a"),
                    7)
               .arg(QString::fromStdString(r.note));
  }
}

int fail(const QString& message) {
  QTextStream(stderr) << "sins-studio characterize: " << message << "\n";
  return kExitError;
}

}  // namespace

int runCharacterize(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Characterise an IMU from a static capture: bias, noise, covariance, overlapping Allan\n"
      "deviation (ARW/VRW at 1 s, bias instability, rate random walk), a comparison with the\n"
      "ADIS16470 datasheet and the noise tuning a fusion filter loads.\n"
      "Input: project CSV with the header t,gx,gy,gz,ax,ay,az,mx,my,mz (SI units)."));
  const QCommandLineOption help_option({QStringLiteral("h"), QStringLiteral("help")},
                                       QStringLiteral("Show this help."));
  const QCommandLineOption input_option(QStringLiteral("input"),
                                        QStringLiteral("Static capture (project CSV)."),
                                        QStringLiteral("FILE"));
  const QCommandLineOption out_option(QStringLiteral("out"),
                                      QStringLiteral("Results as JSON (written atomically)."),
                                      QStringLiteral("FILE"));
  const QCommandLineOption plot_option(
      QStringLiteral("plot"), QStringLiteral("Log-log Allan plot as SVG (PNG needs the GUI)."),
      QStringLiteral("FILE.svg"));
  const QCommandLineOption tuning_option(
      QStringLiteral("tuning"), QStringLiteral("Noise tuning file (key = value) for fuse."),
      QStringLiteral("FILE"));
  parser.addOptions({help_option, input_option, out_option, plot_option, tuning_option});
  if (!parser.parse(args))
    return fail(parser.errorText());
  if (parser.isSet(help_option)) {
    QTextStream(stdout) << "Usage: sins-studio --headless characterize --input FILE --out FILE "
                           "[--plot FILE.svg] [--tuning FILE]\n"
                        << parser.helpText().section(QLatin1Char('\n'), 1);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty())
    return fail(
        QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().front()));
  if (!parser.isSet(input_option) || !parser.isSet(out_option))
    return fail(QStringLiteral("--input and --out are required (see --help)"));
  const QString plot = parser.value(plot_option);
  if (parser.isSet(plot_option)) {
    const QString suffix = QFileInfo(plot).suffix().toLower();
    if (suffix == QStringLiteral("png"))
      return fail(
          QStringLiteral("PNG plots are not supported in headless mode (no QtGui); "
                         "use --plot FILE.svg"));
    if (suffix != QStringLiteral("svg"))
      return fail(QStringLiteral("--plot must name an .svg file, got '%1'").arg(plot));
  }

  const QString input = parser.value(input_option);
  const CsvRead csv = readProjectCsv(input.toStdString());
  if (!csv.ok)
    return fail(QString::fromStdString(csv.error));
  if (csv.samples.empty())
    return fail(QStringLiteral("'%1' has no valid data rows (%2 malformed, first on line %3)")
                    .arg(input)
                    .arg(csv.bad_rows)
                    .arg(csv.first_bad_line));
  const Characterization c = analysis::characterize(csv.samples);
  if (!c.ok)
    return fail(QString::fromStdString(c.error));

  QString error;
  const QByteArray json = QJsonDocument(resultJson(input, csv, c)).toJson(QJsonDocument::Indented);
  if (!saveAtomically(parser.value(out_option), json, error))
    return fail(error);
  if (parser.isSet(plot_option) &&
      !saveAtomically(plot, QByteArray::fromStdString(analysis::allanPlotSvg(c)), error))
    return fail(error);
  if (parser.isSet(tuning_option)) {
    const std::string e =
        analysis::saveNoiseTuning(parser.value(tuning_option).toStdString(), c.tuning);
    if (!e.empty())
      return fail(QString::fromStdString(e));
  }
  printTable(c);
  return kExitOk;
}

}  // namespace sins::headless
