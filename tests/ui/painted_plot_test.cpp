// The painted plotting backend (ui/plot): clean tick values and labels, decimation that keeps
// exactly the per-column extremes of the full-rate data, redraws skipped when nothing changed
// or the plot is hidden, the static layer re-rendered only when a range changes, readouts that
// wrap in narrow docks, the track's scale bar.
#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "gui_test_support.hpp"
#include "ui/plot/axis_ticks.hpp"
#include "ui/plot/min_max_decimation.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/plot/time_series_store.hpp"
#include "ui/plot/xy_track_plot.hpp"

using namespace sins::ui::plot;

class PaintedPlotTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { sins::ui::test::isolateSettings(); }

  void ticksAreCleanNumbers() {
    const AxisTicks fixed = niceTicks(-1.05, 1.05, 6);
    QCOMPARE(fixed.step, 0.5);
    QCOMPARE(fixed.values, (std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0}));
    const AxisTicks range = niceRange(0.013, 0.087, 6);  // raw step 0.0148 -> 0.02
    QCOMPARE(range.step, 0.02);
    QCOMPARE(range.lo, 0.0);
    QVERIFY(std::abs(range.hi - 0.1) < 1e-15);
    QCOMPARE(range.values.size(), std::size_t(6));
    QCOMPARE(niceStep(0.3), 0.5);
    QCOMPARE(niceStep(0.24), 0.25);
    QCOMPARE(niceStep(7.0), 10.0);
    QCOMPARE(niceStep(1.0), 1.0);
  }

  void tickLabelsAreRoundedAndZeroIsZero() {
    QCOMPARE(tickLabel(2.78e-17, 0.2), QStringLiteral("0"));  // the old Qt Charts label
    QCOMPARE(tickLabel(-1.4e-16, 0.5), QStringLiteral("0"));
    QCOMPARE(tickLabel(0.1 * 3, 0.1), QStringLiteral("0.3"));  // 0.30000000000000004
    QCOMPARE(tickLabel(0.25, 0.25), QStringLiteral("0.25"));
    QCOMPARE(tickLabel(-0.5, 0.5), QStringLiteral("-0.5"));
    QCOMPARE(tickLabel(20.0, 5.0), QStringLiteral("20"));
    QCOMPARE(tickLabel(123.0, 1.0), QStringLiteral("123"));
    QCOMPARE(tickLabel(0.002, 0.001), QStringLiteral("0.002"));
    // Every tick of a range whose steps accumulate rounding error still reads cleanly.
    const AxisTicks t = niceRange(-0.31, 0.29, 6);
    for (double v : t.values) {
      const QString label = tickLabel(v, t.step);
      QVERIFY2(!label.contains(QLatin1Char('e')), qPrintable(label));
      QVERIFY2(label.size() <= 5, qPrintable(label));
    }
  }

  // Random data, random column counts: in every pixel column the decimated points have exactly
  // the minimum and maximum of the full-rate samples of that column, and the last point is the
  // last sample.
  void decimationMatchesBruteForceMinMax() {
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int trial = 0; trial < 5; ++trial) {
      const std::size_t n = 5000 + 3000 * static_cast<std::size_t>(trial);
      std::vector<double> t(n), v(n);
      double walk = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        t[i] = 0.0005 * double(i);
        walk += noise(rng);
        v[i] = walk + (i % 997 == 0 ? 50.0 : 0.0);  // spikes must survive
      }
      const int columns = 97 + 211 * trial;
      const double t0 = t.front(), t1 = t.back();
      const auto points = decimateMinMax(
          0, n, [&](std::size_t i) { return t[i]; }, [&](std::size_t i) { return v[i]; }, t0, t1,
          columns);
      QVERIFY(points.size() <= std::size_t(columns + 1) * 4);
      const double per_column = columns / (t1 - t0);
      std::map<long, std::pair<double, double>> expected, got;
      const auto add = [](std::map<long, std::pair<double, double>>& m, long c, double value) {
        auto [it, fresh] = m.try_emplace(c, value, value);
        if (!fresh) {
          it->second.first = std::min(it->second.first, value);
          it->second.second = std::max(it->second.second, value);
        }
      };
      for (std::size_t i = 0; i < n; ++i)
        add(expected, long(std::floor((t[i] - t0) * per_column)), v[i]);
      for (const PlotPoint& p : points)
        add(got, long(std::floor((p.t - t0) * per_column)), p.v);
      QCOMPARE(got, expected);
      QCOMPARE(points.back().v, v.back());
    }
  }

  // The same through the store the plots draw from (full-rate level, one trace of several).
  void storeExtractMatchesBruteForce() {
    TimeSeriesStore store(2);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
    std::vector<double> t;
    std::vector<float> v;
    for (int i = 0; i < 20000; ++i) {
      const float row[2] = {uniform(rng), 0.0f};
      store.append(0.0005 * i, row);
      t.push_back(0.0005 * i);
      v.push_back(row[0]);
    }
    const double t0 = 2.0, t1 = 9.0;
    const int columns = 350;
    const auto points = store.extract(0, t0, t1, columns);
    const double per_column = columns / (t1 - t0);
    std::map<long, std::pair<double, double>> expected, got;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < t0 || t[i] > t1)
        continue;
      const long c = long(std::floor((t[i] - t0) * per_column));
      auto [it, fresh] = expected.try_emplace(c, v[i], v[i]);
      it->second = {std::min<double>(it->second.first, v[i]),
                    std::max<double>(it->second.second, v[i])};
    }
    for (const PlotPoint& p : points) {
      const long c = long(std::floor((p.t - t0) * per_column));
      auto [it, fresh] = got.try_emplace(c, p.v, p.v);
      it->second = {std::min(it->second.first, p.v), std::max(it->second.second, p.v)};
    }
    QCOMPARE(got.size(), expected.size());
    for (const auto& [column, extremes] : expected) {
      QCOMPARE(got[column].first, extremes.first);
      QCOMPARE(got[column].second, extremes.second);
    }
  }

  void redrawIsSkippedWhenNothingChanged() {
    TimeSeriesPlot plot(QStringLiteral("skip"), QStringLiteral("v"), QString());
    plot.addTrace(QStringLiteral("a"), Qt::red);
    plot.setExternalClock(true);
    plot.setYRange(-1.0, 1.0);
    plot.resize(500, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    for (int i = 0; i < 100; ++i)
      plot.appendRow(0.001 * i, {0.5f});
    plot.tick();
    QCOMPARE(plot.redrawCount(), 1);
    QTRY_VERIFY(plot.paintCount() >= 1);
    QCoreApplication::processEvents();
    const int paints = plot.paintCount();
    const int layers = plot.frame().cacheRenders();
    for (int k = 0; k < 5; ++k) {
      plot.tick();  // no new data: no update, no paint
      QCoreApplication::processEvents();
    }
    QCOMPARE(plot.redrawCount(), 1);
    QCOMPARE(plot.paintCount(), paints);

    // New data within the same axis ranges: the traces repaint, the static layer is reused.
    plot.appendRow(0.2, {-0.5f});
    plot.tick();
    QCOMPARE(plot.redrawCount(), 2);
    QTRY_VERIFY(plot.paintCount() > paints);
    QCOMPARE(plot.frame().cacheRenders(), layers);
    QCOMPARE(*plot.plottedLastValue(0), -0.5);

    // Hidden (a closed or tabified-away dock): new data is kept but not drawn.
    plot.hide();
    plot.appendRow(0.3, {0.25f});
    plot.tick();
    QCOMPARE(plot.redrawCount(), 2);
    QVERIFY(plot.isDirty());
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.tick();
    QCOMPARE(plot.redrawCount(), 3);
    QCOMPARE(*plot.plottedLastValue(0), 0.25);
  }

  void readoutWrapsInANarrowDock() {
    TimeSeriesPlot plot(QStringLiteral("narrow"), QStringLiteral("a [m/s²]"),
                        QStringLiteral("m/s²"));
    for (const char* name : {"x", "y", "z", "baseline x", "baseline y", "baseline z"})
      plot.addTrace(QString::fromLatin1(name), Qt::blue);
    plot.resize(1200, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.appendRow(1.0, {1.25f, -2.5f, 9.81f, 0.01f, 0.02f, 0.03f});
    plot.redrawNow();
    QTRY_COMPARE(plot.readoutLineCount(), 1);
    QVERIFY(plot.readoutText().contains(QStringLiteral("baseline z = 0.030")));
    plot.resize(230, 300);
    plot.redrawNow();
    QTRY_VERIFY(plot.readoutLineCount() >= 3);
  }

  void trackHasAScaleBarOfACleanLength() {
    XYTrackPlot track(QStringLiteral("Track"), QStringLiteral("X [m]"), QStringLiteral("Y [m]"));
    track.resize(600, 400);
    track.show();
    QVERIFY(QTest::qWaitForWindowExposed(&track));
    for (int i = 0; i <= 1000; ++i)
      track.appendPoint(0.012 * i, 0.004 * i);  // a 12.6 m diagonal
    const int paints = track.paintCount();
    track.redrawNow();
    QTRY_VERIFY(track.paintCount() > paints);
    const double bar = track.scaleBarMetres();
    QCOMPARE(niceStep(bar), bar);
    QVERIFY2(bar >= 1.0 && bar <= 5.0, qPrintable(QString::number(bar)));
    QVERIFY(track.drawnPointCount() < 1001);  // points on the same pixel are skipped
    QVERIFY(track.drawnPointCount() > 100);
  }
};

QTEST_MAIN(PaintedPlotTest)
#include "painted_plot_test.moc"
