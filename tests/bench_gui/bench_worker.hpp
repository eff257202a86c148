#pragma once
// Stand-in for the GUI's acquisition/fusion worker (the real one is not on this branch yet): the
// simulated device (io/simdev, real-time paced, wire bytes through the decoder) feeding
// core/pipeline's FusionPipeline, with the outputs sent to the main window as FusionBatch values.
// Lives on its own QThread; samples its own thread CPU clock so the bench can read it.
#include <QObject>

#include <atomic>
#include <memory>

#include "io/simdev/simulated_device_source.hpp"
#include "ui/model/fusion_frame.hpp"

namespace sins::pipeline {
class FusionPipeline;
}

namespace sins::benchgui {

class BenchWorker : public QObject {
  Q_OBJECT
 public:
  explicit BenchWorker(io::SimulatedSourceSettings settings);
  ~BenchWorker() override;

  /// CPU time of the worker thread so far, s (any thread may call it once start() ran).
  double threadCpuS() const;
  long long imuSamples() const { return imu_samples_.load(); }

 public slots:
  void start();
  void stop();

 signals:
  void fusionBatch(const sins::ui::FusionBatch& batch);

 private:
  void onSamples(const io::SampleBatch& batch);

  io::SimulatedSourceSettings settings_;
  io::SimulatedDeviceSource* source_ = nullptr;
  std::unique_ptr<pipeline::FusionPipeline> pipeline_;
  std::atomic<long long> imu_samples_{0};
  std::atomic<bool> has_clock_{false};
  std::atomic<int> clock_id_{0};
};

}  // namespace sins::benchgui
