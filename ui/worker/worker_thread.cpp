#include "ui/worker/worker_thread.hpp"

#include "ui/main_window.hpp"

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
  connect(worker_, &FusionWorker::connectionState, window, &MainWindow::onConnectionState,
          kQueued);
  // Hook for the calibration wizard (branch `wizard`): its controller takes sample batches;
  // connect FusionWorker::sensorBatch to it when MainWindow::calibrationWizardOpened fires.
}

}  // namespace sins::ui
