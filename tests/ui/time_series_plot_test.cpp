// The strip chart: batches arrive, the last value is plotted, redraws are coalesced to the
// timer (~30 Hz) however often data comes, pause stops drawing, spans and exports work.
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include "gui_test_support.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/plot/xy_track_plot.hpp"

using sins::ui::plot::TimeSeriesPlot;
using sins::ui::plot::XYTrackPlot;

class TimeSeriesPlotTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { sins::ui::test::isolateSettings(); }

  void showsTheLastValueOfEveryTrace() {
    TimeSeriesPlot plot(QStringLiteral("test"), QStringLiteral("v [m]"), QStringLiteral("m"));
    plot.addTrace(QStringLiteral("a"), Qt::red);
    plot.addTrace(QStringLiteral("b"), Qt::blue);
    plot.resize(600, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    for (int i = 0; i < 5000; ++i)
      plot.appendRow(i * 0.0005, {float(i), float(-i)});
    plot.redrawNow();
    QCOMPARE(*plot.plottedLastValue(0), 4999.0);
    QCOMPARE(*plot.plottedLastValue(1), -4999.0);
    QVERIFY(plot.plottedPointCount(0) <= 4 * 600);
  }

  // 2 kHz in batches of 20 (100 batches per second) for 1.5 s: the chart redraws at the timer's
  // pace, not once per batch or sample.
  void redrawIsCoalesced() {
    TimeSeriesPlot plot(QStringLiteral("test"), QStringLiteral("v"), QString());
    plot.addTrace(QStringLiteral("a"), Qt::red);
    plot.resize(600, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    const int before = plot.redrawCount();
    QElapsedTimer clock;
    clock.start();
    int batches = 0;
    double t = 0.0;
    while (clock.elapsed() < 1500) {
      for (int i = 0; i < 20; ++i, t += 0.0005)
        plot.appendRow(t, {float(std::sin(t))});
      ++batches;
      QTest::qWait(10);
    }
    const int redraws = plot.redrawCount() - before;
    const double seconds = clock.elapsed() / 1000.0;
    qInfo("%d batches, %d redraws in %.2f s (%.1f redraws/s)", batches, redraws, seconds,
          redraws / seconds);
    QVERIFY(redraws >= 5);
    QVERIFY(redraws <= int(seconds * 31.0) + 2);
    QVERIFY(redraws < batches);
  }

  void pauseStopsDrawingButKeepsData() {
    TimeSeriesPlot plot(QStringLiteral("test"), QStringLiteral("v"), QString());
    plot.addTrace(QStringLiteral("a"), Qt::red);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.setPaused(true);
    const int before = plot.redrawCount();
    for (int i = 0; i < 1000; ++i)
      plot.appendRow(i * 0.001, {1.0f});
    QTest::qWait(200);
    QCOMPARE(plot.redrawCount(), before);
    QCOMPARE(plot.store()->sampleCount(), std::size_t(1000));
    plot.setPaused(false);
    QTRY_VERIFY(plot.redrawCount() > before);
  }

  void spansOpenAndClose() {
    TimeSeriesPlot plot(QStringLiteral("test"), QStringLiteral("v"), QString());
    plot.addTrace(QStringLiteral("a"), Qt::red);
    const int zupt = plot.addSpanCategory(QStringLiteral("ZUPT"), Qt::cyan);
    for (int i = 0; i < 1000; ++i) {
      const double t = i * 0.01;
      plot.appendRow(t, {0.0f});
      plot.setSpanActive(zupt, t, std::fmod(t, 2.0) > 1.5);
    }
    QCOMPARE(plot.spanCount(zupt), 5);  // t in (1.5,2), (3.5,4), ... (9.5,10)
  }

  void exportsPngSvgAndCsv() {
    QTemporaryDir dir;
    TimeSeriesPlot plot(QStringLiteral("Export"), QStringLiteral("v [m]"), QStringLiteral("m"));
    plot.addTrace(QStringLiteral("a"), Qt::red);
    plot.resize(500, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    for (int i = 0; i < 100; ++i)
      plot.appendRow(i * 0.1, {float(i)});
    QString error;
    QVERIFY(plot.exportPng(dir.filePath("p.png"), &error));
    QVERIFY(plot.exportSvg(dir.filePath("p.svg"), &error));
    QVERIFY(plot.exportCsv(dir.filePath("p.csv"), &error));
    QVERIFY(QImage(dir.filePath("p.png")).width() == 500);
    QFile svg(dir.filePath("p.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QVERIFY(svg.readAll().contains("<svg"));
    QFile csv(dir.filePath("p.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
    QCOMPARE(lines.front(), QByteArray("t_s,a"));
    QCOMPARE(lines.size(), 101);
    QVERIFY(!plot.exportCsv(QStringLiteral("/nonexistent-dir/x.csv"), &error));
    QVERIFY(error.contains(QStringLiteral("cannot write '/nonexistent-dir/x.csv'")));
  }

  void trackKeepsEqualScaleAndBoundedPoints() {
    XYTrackPlot track(QStringLiteral("Track"), QStringLiteral("X [m]"), QStringLiteral("Y [m]"));
    track.resize(700, 400);
    track.show();
    QVERIFY(QTest::qWaitForWindowExposed(&track));
    for (int i = 0; i < 50000; ++i)
      track.appendPoint(10.0 * std::cos(i * 1e-4), 2.0 * std::sin(i * 1e-4));
    QVERIFY(track.storedPointCount() <= XYTrackPlot::kCapacity);
    track.redrawNow();
    QCOMPARE(track.currentPoint().x(), 10.0 * std::cos(49999 * 1e-4));
    // The layout settles after the axes change; then both axes have the same metres per pixel.
    QTRY_VERIFY(std::abs(track.metresPerPixelX() / track.metresPerPixelY() - 1.0) < 1e-6);
  }
};

QTEST_MAIN(TimeSeriesPlotTest)
#include "time_series_plot_test.moc"
