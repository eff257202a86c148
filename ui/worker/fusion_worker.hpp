#pragma once
// Acquisition and fusion off the UI thread. A FusionWorker lives on its own QThread (see
// WorkerThread); it creates the DataSource in that thread (the serial port must be created where
// it is used), runs every decoded sample through the FusionPipeline, and sends the results to
// the UI as values through queued signals:
//   - fusionBatch: the FusionFrames of the last ~33 ms (one batch per flush, time ordered);
//   - lastOutput: the newest FusionSample at each flush (test hook / numeric readouts);
//   - sensorBatch: the raw IMU + magnetometer samples (for the calibration wizard);
//   - linkStatus once a second (rates, lost samples, CRC errors, worker CPU %);
//   - connectionState on every source state change; settingsApplied after a settings change.
// Requests arrive as queued slots carrying values. Nothing in the UI ever calls into objects
// the worker owns.
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>

#include "core/pipeline/fusion_pipeline.hpp"
#include "io/device/calibration_upload.hpp"
#include "io/source/data_source.hpp"
#include "ui/model/fusion_frame.hpp"
#include "ui/model/fusion_settings.hpp"
#include "ui/model/link_status.hpp"
#include "ui/panels/connection_request.hpp"
#include "ui/worker/frame_conversion.hpp"

namespace sins::io {
class Recorder;
}

namespace sins::ui {

struct WorkerOptions {
  int flush_period_ms = 33;        ///< fusion batches leave about this often (~30 Hz)
  int status_period_ms = 1000;     ///< LinkStatus period
  std::uint16_t sim_dec_rate = 9;  ///< simulated ADIS16470 DEC_RATE: 2000/(N+1) Hz (9: 200 Hz)
  double sim_speed = 1.0;          ///< simulated device pacing: 1 = real time
  std::uint64_t sim_seed = 1;
};

class FusionWorker : public QObject {
  Q_OBJECT
 public:
  explicit FusionWorker(WorkerOptions options = {}, QObject* parent = nullptr);
  ~FusionWorker() override;

  /// Scenario names of the simulated device (static data; safe from any thread).
  static QStringList scenarioNames();
  /// Magnetometer calibration for the live fusion (from the calibration wizard), applied from
  /// the next magnetometer sample. Not a slot (the type's metatype belongs to ui/calib): call it
  /// only in the worker's thread, from a queued functor with the worker as context.
  void applyMagCalibration(const sins::calib::MagCalibration& calibration);
  /// Uploads a calibration to the connected device with the ACK/retry/read-back protocol of
  /// io::CalibrationUploader; calibrationUploadFinished reports the outcome (also when no device
  /// is connected, or an upload is already running). Call it in the worker's thread only, like
  /// applyMagCalibration.
  void uploadCalibration(const sins_wire_calibration_t& calibration);

 public slots:
  void connectSource(const sins::ui::ConnectionRequest& request);
  void disconnectSource();
  /// Non-empty path: start recording the raw stream to a session file; empty: stop.
  void record(const QString& path);
  void applySettings(const sins::ui::FusionSettings& settings);
  void reinitialise();
  void resetTrack();
  /// Stops everything; called in the worker thread before it quits.
  void shutdown();

 signals:
  void fusionBatch(const sins::ui::FusionBatch& batch);
  void lastOutput(const sins::pipeline::FusionSample& sample);
  void sensorBatch(const sins::io::SampleBatch& batch);
  void linkStatus(const sins::ui::LinkStatus& status);
  void connectionState(sins::ui::ConnectionState state, const QString& detail);
  void settingsApplied(const sins::ui::AppliedParams& applied);
  void calibrationUploadFinished(const sins::io::CalibrationUploadResult& result);

 private:
  void ensureTimers();
  void onSamples(const io::SampleBatch& batch);
  void onSourceState(io::SourceState state, const QString& reason);
  void flush();
  void sendStatus();
  void stopSource();
  static double threadCpuSeconds();

  WorkerOptions options_;
  pipeline::PipelineParams params_;
  std::unique_ptr<pipeline::FusionPipeline> pipeline_;
  QPointer<io::DataSource> source_;
  QPointer<io::Recorder> recorder_;
  QPointer<io::CalibrationUploader> uploader_;  ///< the running upload, if any
  QTimer* flush_timer_ = nullptr;
  QTimer* status_timer_ = nullptr;
  FusionBatch pending_;
  pipeline::FusionSample last_sample_;
  bool has_last_ = false;
  Eigen::Vector3d last_mag_uT_ = Eigen::Vector3d::Zero();
  double replay_position_s_ = -1.0, replay_duration_s_ = 0.0;
  wire::DecoderCounters decoder_;  ///< the decoder's counters after the newest batch
  // Rate and CPU bookkeeping, since the previous LinkStatus.
  QElapsedTimer status_clock_;
  std::uint64_t imu_at_status_ = 0, mag_at_status_ = 0;
  double cpu_at_status_s_ = 0.0;
};

}  // namespace sins::ui
