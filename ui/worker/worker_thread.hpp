#pragma once
// Owns the worker's QThread: starts it, moves a FusionWorker onto it, wires it to a MainWindow
// with queued connections only, and on destruction shuts the worker down in its own thread and
// joins. The worker pointer is handed out for connecting signals (and for QSignalSpy in tests),
// never for calling into it from the UI thread.
#include <QObject>
#include <QThread>

#include "ui/worker/fusion_worker.hpp"

namespace sins::ui {

class MainWindow;

class WorkerThread : public QObject {
  Q_OBJECT
 public:
  explicit WorkerThread(WorkerOptions options = {}, QObject* parent = nullptr);
  ~WorkerThread() override;

  /// Requests from the window reach the worker; results reach the window (all queued).
  void attach(MainWindow* window);
  FusionWorker* worker() const { return worker_; }

 private:
  QThread thread_;
  FusionWorker* worker_ = nullptr;
};

/// Registers the worker's value types for queued connections. Idempotent.
void registerWorkerMetaTypes();

}  // namespace sins::ui
