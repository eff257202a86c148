#pragma once
// IMU characterisation (issue #11) in the GUI: a static capture from the live source (the user
// keeps the sensor still; elapsed time, sample count, Stop, a minimum-duration warning), or an
// existing project CSV; the analysis (core/analysis: Allan deviation of six axes, read-offs,
// tuning) runs on its own thread and reports through queued signals; the results are the table
// "this unit vs datasheet" (bias instability in both conventions) and log-log Allan plots with
// the fitted -1/2, 0, +1/2 slope lines and the one-sigma bands. Exports the noise JSON and the
// tuning file `fuse --tuning` loads. Samples arrive through onSamples (the worker's sensorBatch).
#include <QPointer>
#include <QWidget>

#include <atomic>
#include <memory>
#include <vector>

#include "core/analysis/characterization.hpp"
#include "io/source/data_source.hpp"

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QThread;

namespace sins::ui {

class LogLogPlot;

using CharacterizationPtr = std::shared_ptr<const analysis::Characterization>;

class CharacterisationView : public QWidget {
  Q_OBJECT
 public:
  /// Below this the bias instability is barely inside the record: the user is warned, s.
  static constexpr double kMinimumDuration_s = 600.0;

  explicit CharacterisationView(QWidget* parent = nullptr);
  ~CharacterisationView() override;

  bool capturing() const { return capturing_; }
  bool analysing() const { return job_thread_ != nullptr; }
  const std::vector<ImuSample>& capturedSamples() const { return samples_; }
  const analysis::Characterization* result() const { return result_.get(); }
  QTableWidget* table() const { return table_; }
  LogLogPlot* gyroPlot() const { return gyro_plot_; }
  LogLogPlot* accPlot() const { return acc_plot_; }
  QString statusText() const;

  /// Writes the noise JSON (same content as `characterize --out`) / the tuning file.
  bool exportJson(const QString& path, QString* error) const;
  bool exportTuning(const QString& path, QString* error) const;
  /// What the export buttons do once a path is chosen: export, then the status line and, when
  /// not saved, the error dialog with the reason.
  void exportJsonTo(const QString& path);
  void exportTuningTo(const QString& path);

 public slots:
  void onSamples(const sins::io::SampleBatch& batch);
  void startCapture();
  /// Ends the capture and analyses what was captured.
  void stopCapture();
  /// Analyses `samples` off the GUI thread (replaces any previous result).
  void analyse(std::vector<sins::ImuSample> samples, const QString& description);
  /// File dialogs (the buttons).
  void analyseFile();
  void exportJsonDialog();
  void exportTuningDialog();

 signals:
  /// The analysis ended: ok, or the reason in words.
  void analysisFinished(bool ok, const QString& message);
  /// Internal: from the analysis thread (queued).
  void analysisProgress(double fraction);
  void analysisDone(sins::ui::CharacterizationPtr result);

 private:
  void onAnalysisDone(const CharacterizationPtr& result);
  void updateCaptureStatus();
  void showResult(const analysis::Characterization& c);
  void setStatus(const QString& text);
  /// Status line and, when not saved, the error dialog with the reason.
  void reportSave(const QString& path, bool saved, const QString& error);

  bool capturing_ = false;
  std::vector<ImuSample> samples_;
  QString description_;
  CharacterizationPtr result_;
  QThread* job_thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;

  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* file_ = nullptr;
  QPushButton* export_json_ = nullptr;
  QPushButton* export_tuning_ = nullptr;
  QSpinBox* target_min_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* warning_ = nullptr;
  QTableWidget* table_ = nullptr;
  LogLogPlot* gyro_plot_ = nullptr;
  LogLogPlot* acc_plot_ = nullptr;
};

}  // namespace sins::ui
