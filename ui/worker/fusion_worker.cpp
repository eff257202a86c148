#include "ui/worker/fusion_worker.hpp"

#include <QDateTime>
#include <QMetaMethod>

#include <ctime>

#include "core/sim/scenario.hpp"
#include "io/record/recorder.hpp"
#include "io/replay/replay_source.hpp"
#include "io/serial/serial_source.hpp"
#include "io/simdev/simulated_device_source.hpp"
#include "sins/version.hpp"

namespace sins::ui {
namespace {

ConnectionState toConnectionState(io::SourceState s) {
  switch (s) {
    case io::SourceState::Disconnected:
    case io::SourceState::Finished:
      return ConnectionState::kDisconnected;
    case io::SourceState::Connecting:
      return ConnectionState::kConnecting;
    case io::SourceState::Connected:
      return ConnectionState::kConnected;
    case io::SourceState::Reconnecting:
      return ConnectionState::kReconnecting;
    case io::SourceState::Stalled:
      return ConnectionState::kStalled;
    case io::SourceState::Replaying:
    case io::SourceState::Paused:
      return ConnectionState::kReplaying;
    case io::SourceState::Error:
      return ConnectionState::kError;
  }
  return ConnectionState::kError;
}

}  // namespace

FusionWorker::FusionWorker(WorkerOptions options, QObject* parent)
    : QObject(parent), options_(options) {
  io::registerIoMetaTypes();
  params_ = toPipelineParams(FusionSettings{});
  pipeline_ = std::make_unique<pipeline::FusionPipeline>(params_);
}

FusionWorker::~FusionWorker() = default;

QStringList FusionWorker::scenarioNames() {
  QStringList names;
  for (const sim::ScenarioInfo& info : sim::listScenarios())
    names << QString::fromStdString(info.name);
  return names;
}

void FusionWorker::ensureTimers() {
  // Created lazily, in the worker thread (the first slot call runs there).
  if (flush_timer_)
    return;
  flush_timer_ = new QTimer(this);
  flush_timer_->setInterval(options_.flush_period_ms);
  connect(flush_timer_, &QTimer::timeout, this, &FusionWorker::flush);
  status_timer_ = new QTimer(this);
  status_timer_->setInterval(options_.status_period_ms);
  connect(status_timer_, &QTimer::timeout, this, &FusionWorker::sendStatus);
}

void FusionWorker::connectSource(const ConnectionRequest& request) {
  ensureTimers();
  stopSource();
  pipeline_ = std::make_unique<pipeline::FusionPipeline>(params_);
  pending_.clear();
  has_last_ = false;
  last_mag_uT_.setZero();
  decoder_ = {};
  replay_position_s_ = -1.0;

  io::DataSource* source = nullptr;
  switch (request.kind) {
    case SourceKind::kSimulatedDevice: {
      io::SimulatedSourceSettings s;
      const std::string name =
          request.scenario.isEmpty() ? std::string("static") : request.scenario.toStdString();
      if (!sim::isKnownScenario(name)) {
        emit connectionState(ConnectionState::kError,
                             tr("unknown scenario \"%1\"").arg(request.scenario));
        return;
      }
      s.device.scenario = sim::scenarioDefaults(name);
      s.device.device.dec_rate = options_.sim_dec_rate;
      s.device.seed = options_.sim_seed;
      s.speed = options_.sim_speed;
      source = new io::SimulatedDeviceSource(s, this);
      break;
    }
    case SourceKind::kSerialPort: {
      io::SerialSettings s;
      s.port = request.port_path;
      s.baud_rate = request.baud;
      source = new io::SerialSource(s, this);  // its QSerialPort is created in start(), here
      wire::StreamFormat format = wire::StreamFormat::Auto;
      if (!wire::streamFormatFromName(request.protocol.toStdString(), &format)) {
        delete source;
        emit connectionState(ConnectionState::kError,
                             tr("unknown protocol \"%1\"").arg(request.protocol));
        return;
      }
      source->setStreamFormat(format);
      break;
    }
    case SourceKind::kReplayFile: {
      io::ReplaySettings s;
      s.path = request.replay_path;
      auto* replay = new io::ReplaySource(s, this);
      connect(replay, &io::ReplaySource::positionChanged, this, [this](double pos, double dur) {
        replay_position_s_ = pos;
        replay_duration_s_ = dur;
      });
      source = replay;
      break;
    }
  }
  source_ = source;
  connect(source, &io::DataSource::samplesDecoded, this, &FusionWorker::onSamples);
  connect(source, &io::DataSource::stateChanged, this, &FusionWorker::onSourceState);
  status_clock_.start();
  imu_at_status_ = mag_at_status_ = 0;
  cpu_at_status_s_ = threadCpuSeconds();
  flush_timer_->start();
  status_timer_->start();
  emit connectionState(ConnectionState::kConnecting, source->description());
  source->start();
}

void FusionWorker::stopSource() {
  if (recorder_) {
    recorder_->stop();
    delete recorder_.data();
  }
  if (source_) {
    io::DataSource* s = source_.data();
    source_ = nullptr;
    s->disconnect(this);
    s->stop();
    s->deleteLater();
  }
}

void FusionWorker::disconnectSource() {
  ensureTimers();
  stopSource();
  flush();  // the last frames and the last output reach the UI before the state does
  flush_timer_->stop();
  sendStatus();
  status_timer_->stop();
  emit connectionState(ConnectionState::kDisconnected, QString());
}

void FusionWorker::shutdown() {
  if (flush_timer_)
    disconnectSource();
}

void FusionWorker::record(const QString& path) {
  if (path.isEmpty()) {
    if (recorder_) {
      recorder_->stop();
      delete recorder_.data();
    }
    sendStatus();
    return;
  }
  if (!source_) {
    emit connectionState(ConnectionState::kError, tr("connect before recording"));
    return;
  }
  if (recorder_)
    delete recorder_.data();
  auto* recorder = new io::Recorder(this);
  io::SessionHeader header;
  header.app_name = QString::fromUtf8(kAppName);
  header.app_version = QString::fromUtf8(kVersion);
  header.start_time_iso8601 = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
  header.source_description = source_->description();
  if (!recorder->start(path, header)) {
    const QString error = recorder->error();
    delete recorder;
    emit connectionState(toConnectionState(source_->state()),
                         tr("recording failed: %1").arg(error));
    return;
  }
  connect(source_.data(), &io::DataSource::bytesReceived, recorder, &io::Recorder::append);
  // A write error (disk full, file size limit) stops the recording; acquisition goes on and the
  // user sees the OS's reason with the file and the byte it got to.
  connect(recorder, &io::Recorder::recordingFailed, this, [this](const QString& error) {
    const ConnectionState state =
        source_ ? toConnectionState(source_->state()) : ConnectionState::kDisconnected;
    emit connectionState(state, tr("recording failed: %1").arg(error));
    sendStatus();
  });
  recorder_ = recorder;
  sendStatus();
}

void FusionWorker::applySettings(const FusionSettings& settings) {
  params_ = toPipelineParams(settings, params_);
  pipeline_->setParams(params_);
  emit settingsApplied(summarise(pipeline_->params(), pipeline_->counters()));
}

void FusionWorker::reinitialise() {
  pipeline_->reinitialise();
  emit settingsApplied(summarise(pipeline_->params(), pipeline_->counters()));
}

void FusionWorker::resetTrack() {
  pipeline_->resetTrack();
}

void FusionWorker::applyMagCalibration(const calib::MagCalibration& calibration) {
  params_.mag_calibration = calibration;
  pipeline_->setParams(params_);
  emit settingsApplied(summarise(pipeline_->params(), pipeline_->counters()));
}

void FusionWorker::uploadCalibration(const sins_wire_calibration_t& calibration) {
  io::CalibrationUploadResult refused;
  if (!source_)
    refused.error = tr("no device connected: connect the device first");
  else if (uploader_)
    refused.error = tr("an upload is already running");
  if (!refused.error.isEmpty()) {
    emit calibrationUploadFinished(refused);
    return;
  }
  // Parented to the worker, not the source: if the source goes away mid-upload, the uploader
  // still times out and reports.
  uploader_ = new io::CalibrationUploader(source_.data(), {}, this);
  auto reported = std::make_shared<bool>(false);
  connect(uploader_.data(), &io::CalibrationUploader::finished, this,
          [this, reported](const io::CalibrationUploadResult& result) {
            *reported = true;
            if (uploader_)
              uploader_->deleteLater();
            emit calibrationUploadFinished(result);
          });
  // A send that fails at once reports through finished() before upload() returns.
  if (!uploader_->upload(calibration) && !*reported) {
    uploader_->deleteLater();
    refused.error = tr("the device cannot take commands");
    emit calibrationUploadFinished(refused);
  }
}

void FusionWorker::onSamples(const io::SampleBatch& batch) {
  decoder_ = batch.decoder;
  if (isSignalConnected(QMetaMethod::fromSignal(&FusionWorker::sensorBatch)) &&
      (!batch.imu.empty() || !batch.mag.empty())) {
    io::SampleBatch raw;
    raw.imu = batch.imu;
    raw.mag = batch.mag;
    raw.counters = batch.counters;
    raw.decoder = batch.decoder;
    emit sensorBatch(raw);
  }
  // Merge by time: a magnetometer sample is queued before the first IMU step at or after it.
  std::size_t m = 0;
  pending_.reserve(pending_.size() + batch.imu.size());
  for (const ImuSample& imu : batch.imu) {
    while (m < batch.mag.size() && batch.mag[m].t_s <= imu.t_s) {
      pipeline_->processMag(batch.mag[m]);
      last_mag_uT_ = batch.mag[m].mag_sensor_uT;
      ++m;
    }
    last_sample_ = pipeline_->processImu(imu);
    has_last_ = true;
    pending_.push_back(toFusionFrame(last_sample_, imu, last_mag_uT_));
  }
  for (; m < batch.mag.size(); ++m) {
    pipeline_->processMag(batch.mag[m]);
    last_mag_uT_ = batch.mag[m].mag_sensor_uT;
  }
}

void FusionWorker::flush() {
  if (pending_.empty())
    return;
  FusionBatch out;
  out.swap(pending_);
  pending_.reserve(out.size());
  emit fusionBatch(out);
  if (has_last_)
    emit lastOutput(last_sample_);
}

void FusionWorker::onSourceState(io::SourceState state, const QString& reason) {
  QString detail = reason;
  if (source_ && detail.isEmpty())
    detail = source_->description();
  emit connectionState(toConnectionState(state), detail);
}

double FusionWorker::threadCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
    return 0.0;
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

void FusionWorker::sendStatus() {
  LinkStatus status;
  const double wall_s = status_clock_.isValid() ? status_clock_.nsecsElapsed() * 1e-9 : 0.0;
  const double cpu_s = threadCpuSeconds();
  const auto& c = pipeline_->counters();
  if (wall_s > 0.05) {
    status.imu_rate_hz = double(c.imu_samples - imu_at_status_) / wall_s;
    status.mag_rate_hz = double(c.mag_samples - mag_at_status_) / wall_s;
    status.worker_cpu_percent = 100.0 * (cpu_s - cpu_at_status_s_) / wall_s;
  }
  imu_at_status_ = c.imu_samples;
  mag_at_status_ = c.mag_samples;
  cpu_at_status_s_ = cpu_s;
  status_clock_.start();
  status.lost_samples = static_cast<long long>(decoder_.lost_samples);
  status.crc_errors = static_cast<long long>(decoder_.crc_errors);
  status.recording = recorder_ && recorder_->isRecording();
  if (replay_position_s_ >= 0.0)
    status.detail = tr("replay %1 / %2 s")
                        .arg(replay_position_s_, 0, 'f', 1)
                        .arg(replay_duration_s_, 0, 'f', 1);
  emit linkStatus(status);
}

}  // namespace sins::ui
