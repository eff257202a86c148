#pragma once
// The calibration wizard's controller: a plain QObject on the GUI thread that receives sample
// values (the worker's samplesDecoded batches, or a recorded/simulated stream), runs the steps
// (hold still, rotation capture, result, verify, export) with the engine of core/calib, and
// answers the wizard through value signals. connectToWizard() wires both directions.
//
// The final fit is calib::calibrateMagnetometer on the kept capture points, with each point's
// accelerometer sample paired exactly like `sins-studio --headless calibrate` pairs them (the
// latest IMU sample within 0.05 s), so the exported JSON equals the headless one.
#include <QObject>
#include <QString>

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/calib/mag_board.hpp"
#include "core/calib/mag_calibration.hpp"
#include "core/calib/mag_coverage.hpp"
#include "io/device/calibration_upload.hpp"
#include "io/source/data_source.hpp"
#include "ui/calib/capture_settings.hpp"
#include "ui/calib/export_page.hpp"
#include "ui/model/mag_point_batch.hpp"

Q_DECLARE_METATYPE(sins::calib::MagCalibration)

namespace sins::ui {

class CalibrationWizard;

struct CalibrationSessionParams {
  // Hold still.
  double max_still_gyro_std_rad_s = 0.02;   ///< gyro noise above this: the board moved
  double max_still_gyro_rate_rad_s = 0.05;  ///< |mean gyro| above this: it was turning
  double max_still_acc_std_m_s2 = 0.15;     ///< accelerometer noise above this: it moved
  double max_gravity_error_m_s2 = 0.5;      ///< | |a| - 1 g | above this: not resting
  // Capture.
  double refit_interval_s = 0.5;              ///< live refit at most every this much sample time
  std::size_t min_points_live_fit = 100;      ///< points before the first live fit
  double acc_pairing_window_s = 0.05;         ///< as the headless calibrate: IMU sample this close
  double jump_uT = 5.0;                       ///< |m| step between samples that marks a disturbance
  double max_field_deviation_percent = 8.0;   ///< once fitted: | |m_cal| - field | beyond this
  double trusted_fit_variance_percent = 2.0;  ///< live fit good enough to gate on |m_cal| ...
  double trusted_fit_max_gaps_percent = 30.0;  ///< ... and covering this much of the sphere
  std::size_t max_points = 200000;             ///< capture stops (on request semantics) here
};

class CalibrationSession : public QObject {
  Q_OBJECT
 public:
  enum class Step { kIdle, kHoldStill, kCapture, kResult, kVerify };

  explicit CalibrationSession(QObject* parent = nullptr,
                              CalibrationSessionParams params = CalibrationSessionParams{});

  /// Wires the wizard's request signals to this session and this session's answers to the
  /// wizard's slots.
  void connectToWizard(CalibrationWizard* wizard);

  Step step() const { return step_; }
  /// The points the final fit used (capture points minus disturbances), raw, sensor frame, uT.
  const std::vector<Eigen::Vector3d>& keptPoints() const { return mag_uT_; }
  /// Their accelerometer samples (same length when every point had one, else empty).
  std::vector<Eigen::Vector3d> keptAccelerations() const;
  const std::vector<double>& keptTimes() const { return t_s_; }
  std::size_t excludedCount() const { return excluded_count_; }
  /// The last fit (live or final); nullopt before any.
  const std::optional<calib::MagCalibrationResult>& result() const { return result_; }
  const calib::MagCalibrationParams& engineParams() const { return engine_; }
  /// The final fit's board check (axis map and alignment); measured = false before it or
  /// without accelerometer samples.
  const calib::MagBoardCheck& boardCheck() const { return board_; }

  /// Sensor-frame axes (e.g. "+Z", "-X") around which no capture point lies, most missing
  /// first; empty when the sphere is covered.
  std::vector<std::string> missingDirections() const;

 public slots:
  void onSamples(const sins::io::SampleBatch& batch);
  void startHoldStill(const sins::ui::CalibrationCaptureSettings& settings);
  void startCapture(const sins::ui::CalibrationCaptureSettings& settings);
  void stopCapture();
  void startVerify();
  void stopVerify();
  void exportCalibration(sins::ui::CalibrationExportFormat format, const QString& path);
  void requestUpload();
  void requestApply();
  /// The worker's outcome of uploadCalibrationRequested.
  void onUploadResult(const sins::io::CalibrationUploadResult& result);

 signals:
  void stillnessResult(const sins::ui::StillnessResult& result);
  void magPoints(const sins::ui::MagPointBatch& batch);
  void coverage(const sins::ui::CoverageState& coverage);
  void liveFit(const sins::ui::EllipsoidFit& fit, const QStringList& metric_lines);
  void captureFinished(const QString& why);
  void resultReady(const sins::ui::CalibrationResultCard& card);
  void verifyMagnitude(double t_s, double magnitude_uT);
  void exportResult(bool ok, const QString& message);
  /// For the worker: upload this calibration to the device and read it back.
  void uploadCalibrationRequested(const sins::calib::MagCalibration& calibration);
  /// For the worker: use this calibration in the live fusion from now on.
  void applyCalibrationRequested(const sins::calib::MagCalibration& calibration);

 private:
  void holdStillSamples(const io::SampleBatch& batch);
  void captureSamples(const io::SampleBatch& batch);
  void verifySamples(const io::SampleBatch& batch);
  void finishHoldStill();
  void refit(bool final_fit = false);
  void finishCapture(const QString& why);
  bool isDisturbed(const Eigen::Vector3d& m_uT) const;
  CoverageState coverageState() const;
  CalibrationResultCard resultCard() const;
  bool exportable(QString* why) const;

  CalibrationSessionParams params_;
  calib::MagCalibrationParams engine_;
  CalibrationCaptureSettings settings_;
  Step step_ = Step::kIdle;

  // Hold still: sums over the window.
  double hold_t0_ = -1.0;
  std::vector<Eigen::Vector3d> hold_gyro_, hold_acc_, hold_mag_;

  // Capture.
  calib::MagCoverage coverage_;
  std::vector<Eigen::Vector3d> mag_uT_, acc_m_s2_;
  std::vector<double> t_s_;
  bool acc_for_all_ = true;
  bool have_acc_ = false;
  double t_acc_ = 0.0;
  Eigen::Vector3d last_acc_ = Eigen::Vector3d::Zero();
  double last_norm_uT_ = -1.0;
  double last_refit_t_ = -1e300;
  std::size_t excluded_count_ = 0;
  bool disturbance_ = false;
  std::optional<calib::MagCalibrationResult> result_;
  calib::MagBoardCheck board_;  ///< of the final fit
  bool final_ = false;
};

using io::toWireCalibration;

/// Pushes the samples of a recorded or simulated stream with t_begin_s <= t < t_end_s through
/// `session` in batches of `batch_s` of sample time, as fast as possible (for tests and for use
/// without the worker). Samples must be in time order. Returns the number of batches sent.
int feedSamples(CalibrationSession& session, const std::vector<ImuSample>& imu,
                const std::vector<MagSample>& mag, double t_begin_s, double t_end_s,
                double batch_s = 0.1);

}  // namespace sins::ui
