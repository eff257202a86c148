// The plot export (PNG, SVG, CSV) through io::OutputFile: written whole when it can be, and
// otherwise the error dialog with the reason, the previous file unchanged (issue #21).
#include <QtTest/QtTest>

#include "gui_test_support.hpp"
#include "save_faults_support.hpp"
#include "ui/plot/plot_export.hpp"
#include "ui/plot/time_series_plot.hpp"

using namespace sins::ui;

class PlotExportFaultsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void exportsWholeFilesOrShowsTheReason() {
    plot::TimeSeriesPlot plot(QStringLiteral("gyro"), QStringLiteral("rad/s"), QString());
    plot.addTrace(QStringLiteral("x"), Qt::red);
    plot.setExternalClock(true);
    plot.resize(500, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    for (int i = 0; i < 200; ++i)
      plot.appendRow(0.01 * i, {float(i % 17) * 0.1f});
    plot.tick();

    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("ok.png")),
                  svg = dir.filePath(QStringLiteral("ok.svg")),
                  csv = dir.filePath(QStringLiteral("ok.csv"));
    QVERIFY(plot::exportPlotTo(&plot, plot, png));
    QVERIFY(plot::exportPlotTo(&plot, plot, svg));
    QVERIFY(plot::exportPlotTo(&plot, plot, csv));
    QVERIFY(test::takeErrorDialogText().isEmpty());
    QVERIFY(test::fileBytes(png).startsWith("\x89PNG"));
    QVERIFY(test::fileBytes(svg).contains("</svg>"));
    const QList<QByteArray> lines = test::fileBytes(csv).split('\n');
    QCOMPARE(lines.front(), QByteArray("t_s,x"));
    QCOMPARE(lines.size(), 202);  // header, 200 rows, the empty piece after the last newline

    for (const char* name : {"plot.png", "plot.svg", "plot.csv"}) {
      test::checkSaveFaults(
          [&](const QString& path) { return plot::exportPlotTo(&plot, plot, path); },
          QString::fromLatin1(name));
      if (QTest::currentTestFailed())
        return;
    }
  }
};

QTEST_MAIN(PlotExportFaultsTest)
#include "plot_export_faults_test.moc"
