#include "ui/calib/calibration_wizard.hpp"

#include "ui/calib/capture_page.hpp"
#include "ui/calib/hold_still_page.hpp"
#include "ui/calib/results_page.hpp"
#include "ui/calib/source_page.hpp"
#include "ui/calib/verify_page.hpp"

namespace sins::ui {

CalibrationWizard::CalibrationWizard(QWidget* parent) : QWizard(parent) {
  setObjectName(QStringLiteral("CalibrationWizard"));
  setWindowTitle(tr("Magnetometer calibration"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnStartPage, true);
  setOption(QWizard::HaveFinishButtonOnEarlyPages, false);
  source_ = new SourcePage(this);
  hold_ = new HoldStillPage(this);
  capture_ = new CapturePage(this);
  results_ = new ResultsPage(this);
  verify_ = new VerifyPage(this);
  export_ = new ExportPage(this);
  setPage(kSourcePage, source_);
  setPage(kHoldStillPage, hold_);
  setPage(kCapturePage, capture_);
  setPage(kResultsPage, results_);
  setPage(kVerifyPage, verify_);
  setPage(kExportPage, export_);
  resize(1200, 860);

  connect(hold_, &HoldStillPage::startRequested, this,
          [this] { emit holdStillRequested(captureSettings()); });
  connect(capture_, &CapturePage::startRequested, this, [this] {
    captured_ = MagPointBatch{};
    emit captureStartRequested(captureSettings());
  });
  connect(capture_, &CapturePage::stopRequested, this, &CalibrationWizard::captureStopRequested);
  connect(verify_, &VerifyPage::startRequested, this, &CalibrationWizard::verifyStartRequested);
  connect(verify_, &VerifyPage::stopRequested, this, &CalibrationWizard::verifyStopRequested);
  connect(export_, &ExportPage::exportRequested, this, &CalibrationWizard::exportRequested);
  connect(export_, &ExportPage::uploadRequested, this, &CalibrationWizard::uploadRequested);
  connect(export_, &ExportPage::applyRequested, this, &CalibrationWizard::applyRequested);
}

CalibrationCaptureSettings CalibrationWizard::captureSettings() const {
  return source_->settings();
}

void CalibrationWizard::onStillnessResult(const StillnessResult& result) {
  hold_->setResult(result);
}

void CalibrationWizard::onMagPoints(const MagPointBatch& batch) {
  capture_->appendPoints(batch);
  // Bounded like the cloud: the result page shows at most the cloud's capacity.
  if (captured_.mag_sensor_uT.size() < std::size_t(200000)) {
    captured_.mag_sensor_uT.insert(captured_.mag_sensor_uT.end(), batch.mag_sensor_uT.begin(),
                                   batch.mag_sensor_uT.end());
    captured_.t_s.insert(captured_.t_s.end(), batch.t_s.begin(), batch.t_s.end());
    captured_.cell.insert(captured_.cell.end(), batch.cell.begin(), batch.cell.end());
    captured_.excluded.insert(captured_.excluded.end(), batch.excluded.begin(),
                              batch.excluded.end());
  }
}

void CalibrationWizard::onCoverage(const CoverageState& coverage) {
  capture_->setCoverage(coverage);
}

void CalibrationWizard::onLiveFit(const EllipsoidFit& fit, const QStringList& metric_lines) {
  capture_->setLiveFit(fit, metric_lines);
}

void CalibrationWizard::onCaptureFinished(const QString& why) {
  capture_->setFinished(why);
}

void CalibrationWizard::onResult(const CalibrationResultCard& card) {
  results_->setResult(card, captured_);
}

void CalibrationWizard::onVerifyMagnitude(double t_s, double magnitude_uT) {
  verify_->appendMagnitude(t_s, magnitude_uT);
}

void CalibrationWizard::onExportResult(bool ok, const QString& message) {
  export_->setExportResult(ok, message);
}

}  // namespace sins::ui
