#include "ui/worker/worker_thread.hpp"

#include "ui/calib/calibration_session.hpp"
#include "ui/calib/calibration_wizard.hpp"
#include "ui/main_window.hpp"
#include "ui/views/characterisation_view.hpp"

namespace sins::ui {

void registerWorkerMetaTypes() {
  io::registerIoMetaTypes();
  qRegisterMetaType<FusionBatch>("sins::ui::FusionBatch");
  qRegisterMetaType<LinkStatus>("sins::ui::LinkStatus");
  qRegisterMetaType<FusionSettings>("sins::ui::FusionSettings");
  qRegisterMetaType<ConnectionRequest>("sins::ui::ConnectionRequest");
  qRegisterMetaType<ConnectionState>("sins::ui::ConnectionState");
  qRegisterMetaType<AppliedParams>("sins::ui::AppliedParams");
  qRegisterMetaType<pipeline::FusionSample>("sins::pipeline::FusionSample");
  qRegisterMetaType<calib::MagCalibration>("sins::calib::MagCalibration");
  qRegisterMetaType<io::CalibrationUploadResult>("sins::io::CalibrationUploadResult");
}

WorkerThread::WorkerThread(WorkerOptions options, QObject* parent) : QObject(parent) {
  registerWorkerMetaTypes();
  worker_ = new FusionWorker(options);  // no parent: it moves to the thread
  thread_.setObjectName(QStringLiteral("fusion-worker"));
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();
}

WorkerThread::~WorkerThread() {
  // Stop the source in the worker's thread (its objects live there), then join.
  QMetaObject::invokeMethod(worker_, &FusionWorker::shutdown, Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
}

void WorkerThread::attach(MainWindow* window) {
  constexpr auto kQueued = Qt::QueuedConnection;
  window->setScenarios(FusionWorker::scenarioNames());
  connect(window, &MainWindow::connectRequested, worker_, &FusionWorker::connectSource, kQueued);
  connect(window, &MainWindow::disconnectRequested, worker_, &FusionWorker::disconnectSource,
          kQueued);
  connect(window, &MainWindow::recordRequested, worker_, &FusionWorker::record, kQueued);
  connect(window, &MainWindow::settingsChanged, worker_, &FusionWorker::applySettings, kQueued);
  connect(window, &MainWindow::reinitialiseRequested, worker_, &FusionWorker::reinitialise,
          kQueued);
  connect(window, &MainWindow::resetTrackRequested, worker_, &FusionWorker::resetTrack, kQueued);
  connect(worker_, &FusionWorker::fusionBatch, window, &MainWindow::onFusionBatch, kQueued);
  connect(worker_, &FusionWorker::linkStatus, window, &MainWindow::onLinkStatus, kQueued);
  connect(worker_, &FusionWorker::connectionState, window, &MainWindow::onConnectionState, kQueued);
  // The calibration wizard's controller lives on the GUI thread with the wizard; it gets the raw
  // sample batches, hands a finished calibration back to the live fusion and asks the worker to
  // upload it to the device; the worker answers with the uploader's result (all queued, values).
  // The characterisation view captures the raw IMU samples (its analysis has its own thread).
  connect(window, &MainWindow::characterisationOpened, this, [this](CharacterisationView* view) {
    connect(worker_, &FusionWorker::sensorBatch, view, &CharacterisationView::onSamples,
            Qt::QueuedConnection);
  });
  connect(window, &MainWindow::calibrationWizardOpened, this, [this](CalibrationWizard* wizard) {
    auto* session = new CalibrationSession(wizard);
    session->connectToWizard(wizard);
    connect(worker_, &FusionWorker::sensorBatch, session, &CalibrationSession::onSamples,
            Qt::QueuedConnection);
    FusionWorker* worker = worker_;
    connect(
        session, &CalibrationSession::applyCalibrationRequested, worker,
        [worker](const calib::MagCalibration& c) { worker->applyMagCalibration(c); },
        Qt::QueuedConnection);
    connect(
        session, &CalibrationSession::uploadCalibrationRequested, worker,
        [worker](const calib::MagCalibration& c) {
          worker->uploadCalibration(toWireCalibration(c));
        },
        Qt::QueuedConnection);
    connect(worker, &FusionWorker::calibrationUploadFinished, session,
            &CalibrationSession::onUploadResult, Qt::QueuedConnection);
  });
}

}  // namespace sins::ui
