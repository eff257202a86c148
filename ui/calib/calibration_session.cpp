#include "ui/calib/calibration_session.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/calib/axis_map.hpp"
#include "core/calib/sphere_cells.hpp"
#include "core/types/samples.hpp"
#include "io/calib/mag_calibration_file.hpp"
#include "io/file/output_file.hpp"
#include "ui/calib/calibration_wizard.hpp"

namespace sins::ui {
namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::array<float, 3> toFloat3(const Eigen::Vector3d& v) {
  return {float(v.x()), float(v.y()), float(v.z())};
}

/// Mean and RMS over the axes of the per-axis standard deviation.
void meanAndStd(const std::vector<Eigen::Vector3d>& v, Eigen::Vector3d* mean, double* std_dev) {
  *mean = Eigen::Vector3d::Zero();
  *std_dev = 0.0;
  if (v.empty())
    return;
  for (const auto& x : v)
    *mean += x;
  *mean /= double(v.size());
  Eigen::Vector3d var = Eigen::Vector3d::Zero();
  for (const auto& x : v)
    var += (x - *mean).cwiseAbs2();
  var /= double(v.size());
  *std_dev = std::sqrt(var.sum() / 3.0);
}

/// raw = b + W^-1 (field u): the raw-data ellipsoid of a calibration.
EllipsoidFit ellipsoidOf(const calib::MagCalibration& c) {
  EllipsoidFit fit;
  fit.valid = true;
  fit.centre_uT = toFloat3(c.hard_iron_uT);
  const Eigen::Matrix3d m = c.soft_iron_W.ldlt().solve(Eigen::Matrix3d::Identity()) * c.field_uT;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      fit.shape[std::size_t(3 * r + k)] = float(m(r, k));
  fit.field_uT = float(c.field_uT);
  return fit;
}

/// The engine's reason for a failed check whose text starts with `prefix`, else "".
std::string engineReason(const calib::MagAcceptance& a, const std::string& prefix) {
  for (const auto& why : a.failed_checks)
    if (why.rfind(prefix, 0) == 0)
      return why.substr(prefix.size() + 2);
  return {};
}

std::string joinAnd(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0)
      s += i + 1 == items.size() ? " and " : ", ";
    s += items[i];
  }
  return s;
}

}  // namespace

CalibrationSession::CalibrationSession(QObject* parent, CalibrationSessionParams params)
    : QObject(parent), params_(params) {
  qRegisterMetaType<sins::calib::MagCalibration>();
  qRegisterMetaType<sins::io::SampleBatch>();
  qRegisterMetaType<sins::io::CalibrationUploadResult>();
}

void CalibrationSession::connectToWizard(CalibrationWizard* wizard) {
  connect(wizard, &CalibrationWizard::holdStillRequested, this,
          &CalibrationSession::startHoldStill);
  connect(wizard, &CalibrationWizard::captureStartRequested, this,
          &CalibrationSession::startCapture);
  connect(wizard, &CalibrationWizard::captureStopRequested, this, &CalibrationSession::stopCapture);
  connect(wizard, &CalibrationWizard::verifyStartRequested, this, &CalibrationSession::startVerify);
  connect(wizard, &CalibrationWizard::verifyStopRequested, this, &CalibrationSession::stopVerify);
  connect(wizard, &CalibrationWizard::exportRequested, this,
          &CalibrationSession::exportCalibration);
  connect(wizard, &CalibrationWizard::uploadRequested, this, &CalibrationSession::requestUpload);
  connect(wizard, &CalibrationWizard::applyRequested, this, &CalibrationSession::requestApply);

  connect(this, &CalibrationSession::stillnessResult, wizard,
          &CalibrationWizard::onStillnessResult);
  connect(this, &CalibrationSession::magPoints, wizard, &CalibrationWizard::onMagPoints);
  connect(this, &CalibrationSession::coverage, wizard, &CalibrationWizard::onCoverage);
  connect(this, &CalibrationSession::liveFit, wizard, &CalibrationWizard::onLiveFit);
  connect(this, &CalibrationSession::captureFinished, wizard,
          &CalibrationWizard::onCaptureFinished);
  connect(this, &CalibrationSession::resultReady, wizard, &CalibrationWizard::onResult);
  connect(this, &CalibrationSession::verifyMagnitude, wizard,
          &CalibrationWizard::onVerifyMagnitude);
  connect(this, &CalibrationSession::exportResult, wizard, &CalibrationWizard::onExportResult);
}

std::vector<Eigen::Vector3d> CalibrationSession::keptAccelerations() const {
  return acc_for_all_ ? acc_m_s2_ : std::vector<Eigen::Vector3d>{};
}

void CalibrationSession::onSamples(const io::SampleBatch& batch) {
  switch (step_) {
    case Step::kHoldStill:
      holdStillSamples(batch);
      break;
    case Step::kCapture:
      captureSamples(batch);
      break;
    case Step::kVerify:
      verifySamples(batch);
      break;
    case Step::kIdle:
    case Step::kResult:
      break;
  }
}

// ---- Hold still -------------------------------------------------------------------------------

void CalibrationSession::startHoldStill(const CalibrationCaptureSettings& settings) {
  settings_ = settings;
  step_ = Step::kHoldStill;
  hold_t0_ = -1.0;
  hold_gyro_.clear();
  hold_acc_.clear();
  hold_mag_.clear();
}

void CalibrationSession::holdStillSamples(const io::SampleBatch& batch) {
  double t_last = hold_t0_;
  for (const ImuSample& s : batch.imu) {
    if (!s.gyro_body_rad_s.allFinite() || !s.acc_body_m_s2.allFinite())
      continue;
    if (hold_t0_ < 0.0)
      hold_t0_ = s.t_s;
    hold_gyro_.push_back(s.gyro_body_rad_s);
    hold_acc_.push_back(s.acc_body_m_s2);
    t_last = std::max(t_last, s.t_s);
  }
  for (const MagSample& s : batch.mag)
    if (s.mag_sensor_uT.allFinite())
      hold_mag_.push_back(s.mag_sensor_uT);
  if (hold_t0_ >= 0.0 && t_last - hold_t0_ >= settings_.hold_still_s)
    finishHoldStill();
}

void CalibrationSession::finishHoldStill() {
  StillnessResult r;
  Eigen::Vector3d gyro_mean, acc_mean, mag_mean;
  meanAndStd(hold_gyro_, &gyro_mean, &r.gyro_noise_rad_s);
  meanAndStd(hold_acc_, &acc_mean, &r.acc_noise_m_s2);
  meanAndStd(hold_mag_, &mag_mean, &r.mag_noise_uT);
  r.duration_s = settings_.hold_still_s;
  r.gyro_bias_body_rad_s = {gyro_mean.x(), gyro_mean.y(), gyro_mean.z()};
  r.acc_norm_m_s2 = acc_mean.norm();
  const double gravity_error = std::abs(r.acc_norm_m_s2 - kStandardGravity_m_s2);
  if (r.gyro_noise_rad_s > params_.max_still_gyro_std_rad_s ||
      r.acc_noise_m_s2 > params_.max_still_acc_std_m_s2) {
    r.message = format(
        "The board moved during the hold (gyro noise %.2f deg/s, accelerometer noise %.3f "
        "m/s^2); lay it flat, do not touch it and retry.",
        r.gyro_noise_rad_s / kDegToRad, r.acc_noise_m_s2);
  } else if (gyro_mean.norm() > params_.max_still_gyro_rate_rad_s) {
    r.message =
        format("The board was turning at %.2f deg/s during the hold; let it rest and retry.",
               gyro_mean.norm() / kDegToRad);
  } else if (gravity_error > params_.max_gravity_error_m_s2) {
    r.message = format(
        "|a| = %.2f m/s^2 is not 1 g (%.2f m/s^2): the board is being accelerated or the "
        "accelerometer scale is wrong; lay it on a table and retry.",
        r.acc_norm_m_s2, kStandardGravity_m_s2);
  } else {
    r.still = true;
    r.message = format(
        "The board was still: |a| = %.3f m/s^2 (1 g within %.3f m/s^2), gyro "
        "bias %.3f deg/s.",
        r.acc_norm_m_s2, gravity_error, gyro_mean.norm() / kDegToRad);
  }
  step_ = Step::kIdle;
  emit stillnessResult(r);
}

// ---- Capture ----------------------------------------------------------------------------------

void CalibrationSession::startCapture(const CalibrationCaptureSettings& settings) {
  settings_ = settings;
  engine_ = calib::MagCalibrationParams{};
  if (settings.expected_field_uT > 0.0)
    engine_.reference_field_uT = settings.expected_field_uT;
  coverage_.clear();
  mag_uT_.clear();
  acc_m_s2_.clear();
  t_s_.clear();
  acc_for_all_ = true;
  have_acc_ = false;
  last_norm_uT_ = -1.0;
  last_refit_t_ = -1e300;
  excluded_count_ = 0;
  disturbance_ = false;
  result_.reset();
  board_ = calib::MagBoardCheck{};
  final_ = false;
  step_ = Step::kCapture;
}

bool CalibrationSession::isDisturbed(const Eigen::Vector3d& m_uT) const {
  const double norm = m_uT.norm();
  if (last_norm_uT_ >= 0.0 && std::abs(norm - last_norm_uT_) > params_.jump_uT)
    return true;
  // Only a fit that already spans the sphere may judge new points: a young fit would call the
  // first points of an unvisited direction a disturbance and keep the sphere from filling.
  if (result_ && result_->ok && result_->calibration.model == calib::MagModel::kFull &&
      result_->metrics.gaps_percent < params_.trusted_fit_max_gaps_percent &&
      result_->metrics.variance_percent < params_.trusted_fit_variance_percent) {
    const calib::MagCalibration& c = result_->calibration;
    const double deviation = std::abs(c.apply(m_uT).norm() - c.field_uT) / c.field_uT;
    return 100.0 * deviation > params_.max_field_deviation_percent;
  }
  return false;
}

void CalibrationSession::captureSamples(const io::SampleBatch& batch) {
  MagPointBatch points;
  bool excluded_any = false;
  double t_latest = -1e300;
  // Time order across both sensors (IMU first on equal times), as a recording is read.
  std::size_t i = 0, j = 0;
  while (j < batch.mag.size()) {
    if (i < batch.imu.size() && batch.imu[i].t_s <= batch.mag[j].t_s) {
      const ImuSample& s = batch.imu[i++];
      have_acc_ = true;
      t_acc_ = s.t_s;
      last_acc_ = s.acc_body_m_s2;
      continue;
    }
    const MagSample& s = batch.mag[j++];
    if (!s.mag_sensor_uT.allFinite())
      continue;
    const Eigen::Vector3d& m = s.mag_sensor_uT;
    const bool disturbed = isDisturbed(m);
    last_norm_uT_ = m.norm();
    t_latest = std::max(t_latest, s.t_s);
    const Eigen::Vector3d direction = coverage_.state().calibration
                                          ? coverage_.state().calibration->apply(m)
                                          : Eigen::Vector3d(m - coverage_.centre_uT());
    points.mag_sensor_uT.push_back(toFloat3(m));
    points.t_s.push_back(s.t_s);
    points.cell.push_back(calib::sphereCellIndex(direction));
    points.excluded.push_back(disturbed);
    if (disturbed) {
      ++excluded_count_;
      excluded_any = true;
      continue;
    }
    mag_uT_.push_back(m);
    t_s_.push_back(s.t_s);
    if (have_acc_ && std::abs(s.t_s - t_acc_) < params_.acc_pairing_window_s)
      acc_m_s2_.push_back(last_acc_);
    else
      acc_for_all_ = false;
    coverage_.addPoint(m);
  }
  for (; i < batch.imu.size(); ++i) {  // IMU samples after the batch's last mag sample
    have_acc_ = true;
    t_acc_ = batch.imu[i].t_s;
    last_acc_ = batch.imu[i].acc_body_m_s2;
  }
  if (points.mag_sensor_uT.empty())
    return;
  disturbance_ = excluded_any;
  emit magPoints(points);
  if (mag_uT_.size() >= params_.min_points_live_fit &&
      t_latest - last_refit_t_ >= params_.refit_interval_s) {
    last_refit_t_ = t_latest;
    refit();
  }
  emit coverage(coverageState());
  if (result_ && result_->ok && result_->acceptance.accepted)
    finishCapture(tr("Coverage and fit thresholds met: the capture stopped by itself."));
  else if (mag_uT_.size() >= params_.max_points)
    finishCapture(tr("The capture reached its %1 points.").arg(params_.max_points));
}

void CalibrationSession::refit(bool final_fit) {
  const std::vector<Eigen::Vector3d> acc = keptAccelerations();
  result_ = calib::calibrateMagnetometer(mag_uT_, engine_, acc);
  if (!result_->ok)
    return;
  // The board check (alignment from the still poses) belongs to the result, not the live view.
  board_ = final_fit ? calib::describeBoard(mag_uT_, acc, settings_.axis_map_body_sensor, &*result_)
                     : calib::MagBoardCheck{};
  coverage_.setCalibration(result_->calibration);
  const auto& m = result_->metrics;
  const auto& c = result_->calibration;
  QStringList lines;
  lines << QStringLiteral("model: %1").arg(QString::fromLatin1(calib::magModelName(c.model)))
        << QStringLiteral("offset: %1 / %2 / %3 µT")
               .arg(c.hard_iron_uT.x(), 0, 'f', 1)
               .arg(c.hard_iron_uT.y(), 0, 'f', 1)
               .arg(c.hard_iron_uT.z(), 0, 'f', 1)
        << QStringLiteral("field: %1 µT").arg(m.field_uT, 0, 'f', 2)
        << QStringLiteral("fit error: %1 %").arg(m.fit_error_percent, 0, 'f', 2)
        << QStringLiteral("variance: %1 %").arg(m.variance_percent, 0, 'f', 2)
        << QStringLiteral("gaps: %1 %").arg(m.gaps_percent, 0, 'f', 0)
        << QStringLiteral("wobble: %1 %").arg(m.wobble_percent, 0, 'f', 2);
  emit liveFit(ellipsoidOf(c), lines);
}

void CalibrationSession::stopCapture() {
  if (step_ == Step::kCapture)
    finishCapture(tr("Stopped on request."));
}

void CalibrationSession::finishCapture(const QString& why) {
  step_ = Step::kResult;
  if (!mag_uT_.empty())
    refit(true);  // on every kept point (the last live fit may be older)
  final_ = true;
  CoverageState last = coverageState();
  if (result_ && result_->ok && result_->acceptance.accepted) {
    last.has_next_direction = false;
    last.next_sentence = "The sphere is covered well enough: go on to the results.";
  }
  emit coverage(last);
  emit captureFinished(why);
  emit resultReady(resultCard());
}

CoverageState CalibrationSession::coverageState() const {
  CoverageState s;
  const int min_points = std::max(1, coverage_.params().min_points_per_cell);
  for (int cell = 0; cell < calib::kSphereCellCount; ++cell) {
    s.cell_centres.push_back(toFloat3(calib::sphereCellCentre(cell)));
    s.cell_fill.push_back(
        std::min(1.0f, float(coverage_.cellCounts()[std::size_t(cell)]) / float(min_points)));
  }
  s.coverage_fraction = float(coverage_.coveredPercent() / 100.0);
  s.point_count = int(mag_uT_.size());
  const Eigen::Vector3d next = coverage_.nextDirection();
  s.has_next_direction = next.squaredNorm() > 0.0;
  if (s.has_next_direction)
    s.next_direction_sensor = toFloat3(next);
  s.next_sentence = coverage_.nextDirectionSentence();
  s.disturbance = disturbance_;
  return s;
}

std::vector<std::string> CalibrationSession::missingDirections() const {
  // A sensor axis is missing when no covered cell lies within 45 degrees of it; the farthest
  // from any covered cell comes first.
  static const char* kAxes[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  const double cos_limit = std::cos(45.0 * kDegToRad);
  std::vector<std::pair<double, int>> missing;  // (cosine to the nearest covered cell, axis)
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
    double best = -1.0;
    for (int cell = 0; cell < calib::kSphereCellCount; ++cell)
      if (coverage_.cellCounts()[std::size_t(cell)] > 0)
        best = std::max(best, axis.dot(calib::sphereCellCentre(cell)));
    if (best < cos_limit)
      missing.emplace_back(best, k);
  }
  std::stable_sort(missing.begin(), missing.end());
  std::vector<std::string> names;
  for (const auto& m : missing)
    names.emplace_back(kAxes[m.second]);
  return names;
}

CalibrationResultCard CalibrationSession::resultCard() const {
  CalibrationResultCard card;
  const std::vector<std::string> missing = missingDirections();
  const std::string missing_text =
      missing.empty() ? std::string() : "no points around " + joinAnd(missing);
  const double gaps_live = 100.0 - coverage_.coveredPercent();
  if (!result_ || !result_->ok) {
    card.accepted = false;
    const bool coverage_low = gaps_live > engine_.max_gaps_percent;
    card.summary = coverage_low
                       ? "Not enough coverage: the directions around " + joinAnd(missing) +
                             " were never visited; nothing can be exported."
                       : "The fit failed: " + (result_ ? result_->error : std::string("no points"));
    card.checks.push_back({"Coverage (gaps)", format("%.0f %% empty", gaps_live),
                           format("< %.0f %%", engine_.max_gaps_percent), !coverage_low,
                           missing_text});
    return card;
  }
  const calib::MagCalibrationResult& r = *result_;
  const auto& m = r.metrics;
  const auto& p = engine_;
  const auto& a = r.acceptance;
  const bool gaps_ok = m.gaps_percent < p.max_gaps_percent;
  std::string gaps_reason = engineReason(a, "coverage");
  if (!gaps_ok && !missing_text.empty())
    gaps_reason = missing_text + "; " + gaps_reason;
  card.checks.push_back({"Coverage (gaps)", format("%.0f %% empty", m.gaps_percent),
                         format("< %.0f %%", p.max_gaps_percent), gaps_ok, gaps_reason});
  card.checks.push_back({"Variance of |m|", format("%.2f %%", m.variance_percent),
                         format("< %.1f %%", p.max_variance_percent),
                         m.variance_percent < p.max_variance_percent, engineReason(a, "variance")});
  card.checks.push_back({"Wobble", format("%.2f %%", m.wobble_percent),
                         format("< %.1f %%", p.max_wobble_percent),
                         m.wobble_percent < p.max_wobble_percent, engineReason(a, "wobble")});
  card.checks.push_back(
      {"Fit error", format("%.3f µT (%.2f %%)", m.fit_error_uT, m.fit_error_percent),
       format("< %.1f %%", p.max_fit_error_percent), m.fit_error_percent < p.max_fit_error_percent,
       engineReason(a, "fit error")});
  card.checks.push_back({"Field strength", format("%.1f µT", m.field_uT),
                         format("%.0f .. %.0f µT", p.min_field_uT, p.max_field_uT),
                         m.field_uT >= p.min_field_uT && m.field_uT <= p.max_field_uT,
                         engineReason(a, "field strength")});
  if (board_.measured) {
    const calib::MagAlignmentResult& al = board_.alignment;
    card.checks.push_back(
        {"Axis map", calib::axisMapText(r.calibration.axis_map_body_sensor),
         "constant gravity-field angle", al.given_map_fits,
         al.given_map_fits
             ? format("alignment %.2f°, residual %.2f° RMS", al.alignment_angle_deg,
                      al.residual_deg)
             : "wired as " + calib::axisMapText(al.axis_map_body_sensor) + ": set that axis map"});
  }
  card.accepted = a.accepted;
  const std::string model = std::string(calib::magModelName(r.calibration.model));
  if (a.accepted) {
    card.summary = format(
                       "Calibration accepted: all checks passed (%.0f points, %.0f rejected as "
                       "disturbances).",
                       double(m.inlier_count), double(m.outlier_count + excluded_count_)) +
                   " Model: " + model + ".";
  } else if (!gaps_ok) {
    card.summary = "Not enough coverage: the directions around " + joinAnd(missing) +
                   " were never visited; nothing can be exported.";
  } else {
    card.summary = "Calibration rejected: " + a.failed_checks.front();
  }
  card.fit = ellipsoidOf(r.calibration);
  card.calibrated_uT.reserve(mag_uT_.size());
  for (std::size_t k = 0; k < mag_uT_.size(); ++k) {
    const Eigen::Vector3d cal = r.calibration.apply(mag_uT_[k]);
    card.calibrated_uT.push_back(toFloat3(cal));
    card.t_s.push_back(t_s_[k]);
    card.magnitude_raw_uT.push_back(float(mag_uT_[k].norm()));
    card.magnitude_calibrated_uT.push_back(float(cal.norm()));
  }
  return card;
}

// ---- Verify -----------------------------------------------------------------------------------

void CalibrationSession::startVerify() {
  QString why;
  if (!exportable(&why)) {
    emit exportResult(false, why);
    return;
  }
  step_ = Step::kVerify;
}

void CalibrationSession::stopVerify() {
  if (step_ == Step::kVerify)
    step_ = Step::kResult;
}

void CalibrationSession::verifySamples(const io::SampleBatch& batch) {
  const calib::MagCalibration& c = result_->calibration;
  for (const MagSample& s : batch.mag)
    if (s.mag_sensor_uT.allFinite())
      emit verifyMagnitude(s.t_s, c.apply(s.mag_sensor_uT).norm());
}

// ---- Export -----------------------------------------------------------------------------------

bool CalibrationSession::exportable(QString* why) const {
  if (!final_ || !result_) {
    *why = tr("Nothing to export: finish a capture first.");
    return false;
  }
  if (!result_->ok) {
    *why = tr("Nothing exported: the fit failed (%1).").arg(QString::fromStdString(result_->error));
    return false;
  }
  if (!result_->acceptance.accepted) {
    *why = tr("Nothing exported: the calibration was rejected (%1).")
               .arg(QString::fromStdString(result_->acceptance.failed_checks.front()));
    return false;
  }
  return true;
}

void CalibrationSession::exportCalibration(CalibrationExportFormat format, const QString& path) {
  QString why;
  if (!exportable(&why)) {
    emit exportResult(false, why);
    return;
  }
  const io::MagCalibrationRecord record = io::makeMagCalibrationRecord(
      *result_, static_cast<std::uint16_t>(settings_.rm3100_cycle_count), "PNI RM3100");
  std::string text;
  switch (format) {
    case CalibrationExportFormat::kJson:
      text = io::magCalibrationToJson(record);
      break;
    case CalibrationExportFormat::kCHeader:
      text = io::magCalibrationToCHeader(record);
      break;
    case CalibrationExportFormat::kIni:
      text = io::magCalibrationToIni(record);
      break;
  }
  const std::string error = io::writeFileAtomically(path, text);
  if (!error.empty())
    emit exportResult(false, tr("Not saved: %1").arg(QString::fromStdString(error)));
  else
    emit exportResult(true, tr("Saved %1").arg(path));
}

void CalibrationSession::requestUpload() {
  QString why;
  if (!exportable(&why)) {
    emit exportResult(false, why);
    return;
  }
  emit uploadCalibrationRequested(result_->calibration);
}

void CalibrationSession::onUploadResult(const io::CalibrationUploadResult& result) {
  if (!result.ok) {
    emit exportResult(false, tr("Upload failed: %1.").arg(result.error));
    return;
  }
  const QString diff =
      result_ ? io::compareCalibrations(toWireCalibration(result_->calibration), result.read_back)
              : QString();
  if (!diff.isEmpty()) {
    emit exportResult(false, tr("Upload read-back differs: %1").arg(diff));
    return;
  }
  emit exportResult(true, tr("Uploaded to the device. Read-back check passed: the device returned "
                             "the same calibration bit for bit (hard iron and soft iron, 12 "
                             "floats; %1 upload attempt(s), %2 read attempt(s)).")
                              .arg(result.upload_attempts)
                              .arg(result.read_attempts));
}

void CalibrationSession::requestApply() {
  QString why;
  if (!exportable(&why)) {
    emit exportResult(false, why);
    return;
  }
  emit applyCalibrationRequested(result_->calibration);
  emit exportResult(true, tr("Applied to the live fusion."));
}

int feedSamples(CalibrationSession& session, const std::vector<ImuSample>& imu,
                const std::vector<MagSample>& mag, double t_begin_s, double t_end_s,
                double batch_s) {
  auto first = [t_begin_s](const auto& v) {
    return std::size_t(std::lower_bound(v.begin(), v.end(), t_begin_s,
                                        [](const auto& s, double t) { return s.t_s < t; }) -
                       v.begin());
  };
  std::size_t i = first(imu), j = first(mag);
  int batches = 0;
  double t0 = t_begin_s;
  while ((i < imu.size() && imu[i].t_s < t_end_s) || (j < mag.size() && mag[j].t_s < t_end_s)) {
    const double t1 = std::min(t0 + batch_s, t_end_s);
    io::SampleBatch batch;
    for (; i < imu.size() && imu[i].t_s < t1; ++i)
      batch.imu.push_back(imu[i]);
    for (; j < mag.size() && mag[j].t_s < t1; ++j)
      batch.mag.push_back(mag[j]);
    t0 = t1;
    if (batch.imu.empty() && batch.mag.empty())
      continue;
    session.onSamples(batch);
    ++batches;
  }
  return batches;
}

}  // namespace sins::ui
