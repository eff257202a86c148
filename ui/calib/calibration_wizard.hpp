#pragma once
// The guided magnetometer calibration: six steps (settings, hold still, rotation capture,
// result, verify, export). The wizard holds no calibration logic: the engine (core/calib, run
// by the worker) receives the request signals and answers through the slots with values.
#include <QWizard>

#include "ui/calib/capture_settings.hpp"
#include "ui/calib/export_page.hpp"
#include "ui/model/mag_point_batch.hpp"

namespace sins::ui {

class SourcePage;
class HoldStillPage;
class CapturePage;
class ResultsPage;
class VerifyPage;

class CalibrationWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { kSourcePage, kHoldStillPage, kCapturePage, kResultsPage, kVerifyPage, kExportPage };

  explicit CalibrationWizard(QWidget* parent = nullptr);

  CalibrationCaptureSettings captureSettings() const;
  SourcePage* sourcePage() const { return source_; }
  HoldStillPage* holdStillPage() const { return hold_; }
  CapturePage* capturePage() const { return capture_; }
  ResultsPage* resultsPage() const { return results_; }
  VerifyPage* verifyPage() const { return verify_; }
  ExportPage* exportPage() const { return export_; }

 public slots:
  void onStillnessResult(const sins::ui::StillnessResult& result);
  void onMagPoints(const sins::ui::MagPointBatch& batch);
  void onCoverage(const sins::ui::CoverageState& coverage);
  void onLiveFit(const sins::ui::EllipsoidFit& fit, const QStringList& metric_lines);
  /// The engine ended the capture (thresholds met, or after stopRequested).
  void onCaptureFinished(const QString& why);
  void onResult(const sins::ui::CalibrationResultCard& card);
  void onVerifyMagnitude(double t_s, double magnitude_uT);
  void onExportResult(bool ok, const QString& message);

 signals:
  void holdStillRequested(const sins::ui::CalibrationCaptureSettings& settings);
  void captureStartRequested(const sins::ui::CalibrationCaptureSettings& settings);
  void captureStopRequested();
  void verifyStartRequested();
  void verifyStopRequested();
  void exportRequested(sins::ui::CalibrationExportFormat format, const QString& path);
  void uploadRequested();
  void applyRequested();

 private:
  SourcePage* source_ = nullptr;
  HoldStillPage* hold_ = nullptr;
  CapturePage* capture_ = nullptr;
  ResultsPage* results_ = nullptr;
  VerifyPage* verify_ = nullptr;
  ExportPage* export_ = nullptr;
  MagPointBatch captured_;  // every point of the capture, for the raw cloud on the result page
};

}  // namespace sins::ui
