// Bounded memory of the plot buffers: the ring buffer and the three-level time-series store.
#include <QtTest/QtTest>

#include <cmath>

#include "ui/plot/ring_buffer.hpp"
#include "ui/plot/time_series_store.hpp"

using sins::ui::plot::RingBuffer;
using sins::ui::plot::TimeSeriesStore;

class PlotRingBufferTest : public QObject {
  Q_OBJECT
 private slots:
  void ringKeepsTheNewestInOrder() {
    RingBuffer<int> ring(4);
    for (int i = 1; i <= 10; ++i)
      ring.push(i);
    QCOMPARE(ring.size(), std::size_t(4));
    QCOMPARE(ring.capacity(), std::size_t(4));
    QCOMPARE(ring[0], 7);
    QCOMPARE(ring[3], 10);
    QCOMPARE(ring.back(), 10);
    ring.clear();
    QVERIFY(ring.empty());
  }

  void storeRefusesTimeGoingBack() {
    TimeSeriesStore store(1);
    const float v = 1.0f;
    QVERIFY(store.append(1.0, &v));
    QVERIFY(!store.append(0.5, &v));
    QVERIFY(!store.append(std::nan(""), &v));
    QCOMPARE(store.rejectedSamples(), std::size_t(2));
    QCOMPARE(store.sampleCount(), std::size_t(1));
  }

  // An hour at 2 kHz: the bytes held do not change, the history stays within its capacity, and
  // a one-sample spike at minute 10 is still visible in the whole-session view.
  void anHourAt2kHzStaysBounded() {
    TimeSeriesStore store(2);
    const std::size_t bytes_at_start = store.reservedBytes();
    const double rate = 2000.0;
    const long n = long(3600.0 * rate);
    const long spike_at = long(600.0 * rate);
    for (long i = 0; i < n; ++i) {
      const double t = double(i) / rate;
      const float values[2] = {i == spike_at ? 25.0f : float(std::sin(t)), float(t)};
      store.append(t, values);
    }
    QCOMPARE(store.reservedBytes(), bytes_at_start);
    QVERIFY(store.historyBucketCount() <= 8192);
    QVERIFY(store.historyBucketSeconds() >= 0.4);  // compacted several times
    const auto all = store.extract(0, 0.0, 3600.0, 1000);
    QVERIFY(all.size() <= 4 * 1000 + 8);
    double peak = -1e9;
    for (const auto& p : all)
      peak = std::max(peak, p.v);
    QCOMPARE(peak, 25.0);
    // The newest plotted point is the newest sample, at every resolution.
    QCOMPARE(all.back().t, double(n - 1) / rate);
    const auto last_minute = store.extract(1, 3540.0, 3600.0, 800);
    QCOMPARE(last_minute.back().v, double(float(double(n - 1) / rate)));
    const auto last_10s = store.extract(1, 3590.0, 3600.0, 800);
    QCOMPARE(last_10s.back().t, double(n - 1) / rate);
    QVERIFY(last_10s.front().t >= 3590.0);
  }

  void fullRateExportCoversTheWindow() {
    TimeSeriesStore store(1);
    for (int i = 0; i < 100; ++i) {
      const float v = float(i);
      store.append(i * 0.01, &v);
    }
    std::vector<double> t;
    std::vector<std::vector<float>> rows;
    store.fullRate(0.5, 0.99, t, rows);
    QCOMPARE(t.size(), std::size_t(50));
    QCOMPARE(rows.front()[0], 50.0f);
  }
};

QTEST_GUILESS_MAIN(PlotRingBufferTest)
#include "plot_ring_buffer_test.moc"
