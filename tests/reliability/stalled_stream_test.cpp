// Fault: the stream goes quiet (cable intact, device hung). Expected: the source reports
// `stalled` with a reason after the stall timeout and emits no samples while stalled (a gap, not
// zero motion); when bytes come back it is `connected` again and the samples continue.
#include <gtest/gtest.h>

#include "io/serial/serial_source.hpp"
#include "reliability_support.hpp"

namespace {

using namespace sins::io;
using namespace sins::reliability;

TEST(StalledStream, QuietDeviceIsReportedStalledAndNoSamplesAreInvented) {
  coreApp();
  Pty pty;
  ASSERT_TRUE(pty.open());
  SerialSettings s;
  s.port = pty.slave_path;
  s.stall_timeout = std::chrono::milliseconds(200);
  s.watchdog_period = std::chrono::milliseconds(20);
  SerialSource source(s);
  std::vector<sins::ImuSample> imu;
  std::size_t samples_while_stalled = 0;
  QObject::connect(&source, &DataSource::samplesDecoded, [&](const SampleBatch& b) {
    if (source.state() == SourceState::Stalled)
      samples_while_stalled += b.imu.size() + b.mag.size();
    imu.insert(imu.end(), b.imu.begin(), b.imu.end());
  });
  source.start();
  ASSERT_EQ(source.state(), SourceState::Connected) << source.stateReason().toStdString();

  ASSERT_TRUE(pty.write(deviceFrames(0, 200)));
  ASSERT_TRUE(spinUntil([&] { return imu.size() >= 200; }, 3000));
  EXPECT_NE(source.state(), SourceState::Stalled);

  // The device stops sending: within the timeout (plus a watchdog period) the source is stalled.
  ASSERT_TRUE(spinUntil([&] { return source.state() == SourceState::Stalled; }, 2000));
  EXPECT_TRUE(source.stateReason().contains("no bytes")) << source.stateReason().toStdString();
  EXPECT_EQ(source.counters().stalls, 1u);
  spinFor(300);  // stays stalled, and nothing is emitted meanwhile
  EXPECT_EQ(source.state(), SourceState::Stalled);
  EXPECT_EQ(imu.size(), 200u) << "a stalled stream must not produce (zero) samples";

  ASSERT_TRUE(pty.write(deviceFrames(200, 200)));
  ASSERT_TRUE(spinUntil([&] { return imu.size() >= 400; }, 3000));
  EXPECT_TRUE(spinUntil([&] { return source.state() == SourceState::Connected; }, 1000));
  EXPECT_EQ(samples_while_stalled, 0u);
  // The samples after the stall continue the sequence; none was lost inside the app.
  for (std::size_t i = 1; i < imu.size(); ++i)
    ASSERT_EQ(static_cast<std::uint16_t>(imu[i - 1].data_counter + 1), imu[i].data_counter) << i;
  EXPECT_EQ(source.decoderCounters().lost_samples, 0u);
  source.stop();
}

}  // namespace
