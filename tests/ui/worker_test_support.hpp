#pragma once
// Shared by the GUI tests that run the real worker thread (header only: every .cpp in tests/ui
// is its own executable): follow the worker's connection state and connect the main window to
// the simulated device, as a user does from the connection bar.
#include <QObject>
#include <QTest>

#include "ui/main_window.hpp"
#include "ui/worker/worker_thread.hpp"

namespace sins::ui::test {

/// The worker's connection state, delivered in the test's (UI) thread.
struct ConnectionWatch {
  ConnectionState state = ConnectionState::kDisconnected;
  QObject context;

  explicit ConnectionWatch(FusionWorker* worker) {
    QObject::connect(worker, &FusionWorker::connectionState, &context,
                     [this](ConnectionState s, const QString&) { state = s; });
  }
};

/// Asks `window` to connect to the simulated device running `scenario`; true once the worker
/// reports it connected within `timeout_ms`.
inline bool connectSimulatedDevice(MainWindow& window, const ConnectionWatch& watch,
                                   const QString& scenario, int timeout_ms = 5000) {
  ConnectionRequest request;
  request.kind = SourceKind::kSimulatedDevice;
  request.scenario = scenario;
  emit window.connectRequested(request);
  return QTest::qWaitFor([&watch] { return watch.state == ConnectionState::kConnected; },
                         timeout_ms);
}

}  // namespace sins::ui::test
