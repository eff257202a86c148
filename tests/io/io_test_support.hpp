#pragma once
// Helpers for the io tests: a lazily created QCoreApplication (sins_io_tests links gtest_main, so
// there is no main of ours), and an event-loop spin with a deadline.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <functional>

namespace sins::io::test {

inline QCoreApplication* coreApp() {
  static int argc = 1;
  static char name[] = "sins_io_tests";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* app = QCoreApplication::instance() ? QCoreApplication::instance()
                                                              : new QCoreApplication(argc, argv);
  return app;
}

/// Runs the event loop until `done()` or `timeout_ms`; returns done().
inline bool spinUntil(const std::function<bool()>& done, int timeout_ms) {
  coreApp();
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < timeout_ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QThread::usleep(500);
  }
  return done();
}

/// Runs the event loop for `ms` milliseconds.
inline void spinFor(int ms) {
  spinUntil([] { return false; }, ms);
}

}  // namespace sins::io::test
