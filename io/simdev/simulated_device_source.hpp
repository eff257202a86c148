#pragma once
// The simulator behind the DataSource interface: the app's default source. Paced by a QTimer in
// real time (or ×N, or as fast as possible), it delivers the wire bytes a real device would send,
// so the whole decode path runs; host commands sent with sendToDevice() are answered by the
// simulated firmware (SimulatedDevice).
#include <QElapsedTimer>

#include <memory>

#include "io/simdev/simulated_device.hpp"
#include "io/source/data_source.hpp"

class QTimer;

namespace sins::io {

struct SimulatedSourceSettings {
  SimulatedDeviceSettings device;
  double speed = 1.0;  ///< 1 = real time, N = N times faster, 0 = as fast as possible
  int tick_ms = 10;    ///< pacing period (bytes leave in chunks of about this much device time)
  /// As fast as possible: device seconds produced per event-loop turn.
  double fast_step_s = 0.5;
};

class SimulatedDeviceSource : public DataSource {
  Q_OBJECT
 public:
  explicit SimulatedDeviceSource(SimulatedSourceSettings settings, QObject* parent = nullptr);
  ~SimulatedDeviceSource() override;

  QString description() const override;
  /// The simulated firmware (for tests and the UI's "device" panel); null before start().
  const SimulatedDevice* device() const { return device_.get(); }

 public slots:
  void start() override;
  void stop() override;
  /// The bytes reach the simulated firmware; its replies arrive like any received bytes, from the
  /// event loop (never inside this call).
  bool sendToDevice(const QByteArray& bytes) override;

 private:
  void onTick();

  SimulatedSourceSettings settings_;
  std::unique_ptr<SimulatedDevice> device_;
  QTimer* timer_ = nullptr;
  QElapsedTimer wall_;
  double device_time_s_ = 0.0;
  bool running_ = false;
};

}  // namespace sins::io
