#include "tests/bench_gui/bench_worker.hpp"

#include <pthread.h>
#include <time.h>

#include <cstddef>

#include "core/pipeline/fusion_pipeline.hpp"
#include "tests/bench_gui/frame_from_pipeline.hpp"

namespace sins::benchgui {

BenchWorker::BenchWorker(io::SimulatedSourceSettings settings) : settings_(std::move(settings)) {}

BenchWorker::~BenchWorker() = default;

double BenchWorker::threadCpuS() const {
  if (!has_clock_.load())
    return 0.0;
  timespec ts{};
  if (clock_gettime(static_cast<clockid_t>(clock_id_.load()), &ts) != 0)
    return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BenchWorker::start() {
  clockid_t id{};
  if (pthread_getcpuclockid(pthread_self(), &id) == 0) {
    clock_id_.store(static_cast<int>(id));
    has_clock_.store(true);
  }
  pipeline_ = std::make_unique<pipeline::FusionPipeline>();
  source_ = new io::SimulatedDeviceSource(settings_, this);
  connect(source_, &io::DataSource::samplesDecoded, this, &BenchWorker::onSamples);
  source_->start();
}

void BenchWorker::stop() {
  if (source_)
    source_->stop();
}

void BenchWorker::onSamples(const io::SampleBatch& batch) {
  // Magnetometer samples are queued in the AHRS and used at the next IMU step at or after them,
  // so giving the batch's magnetometer samples first keeps their order.
  for (const MagSample& m : batch.mag)
    pipeline_->processMag(m);
  ui::FusionBatch out;
  out.reserve(batch.imu.size());
  for (const ImuSample& imu : batch.imu)
    out.push_back(frameFromPipeline(pipeline_->processImu(imu), imu));
  imu_samples_ += static_cast<long long>(batch.imu.size());
  if (!out.empty())
    emit fusionBatch(out);
}

}  // namespace sins::benchgui
