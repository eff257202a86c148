// Min/max-per-column decimation keeps spikes, the first and last samples, and bounds the count.
#include <QtTest/QtTest>

#include <cmath>
#include <vector>

#include "ui/plot/min_max_decimation.hpp"

using sins::ui::plot::decimateMinMax;

class PlotDecimationTest : public QObject {
  Q_OBJECT
 private slots:
  void keepsExtremesPerColumn() {
    std::vector<double> t, v;
    for (int i = 0; i < 100000; ++i) {
      t.push_back(i * 1e-3);
      v.push_back(std::sin(i * 1e-3));
    }
    v[31234] = 9.0;   // positive spike
    v[77777] = -7.0;  // negative spike
    const auto out = decimateMinMax(
        0, t.size(), [&](std::size_t i) { return t[i]; }, [&](std::size_t i) { return v[i]; }, 0.0,
        100.0, 500);
    QVERIFY(out.size() <= 4 * 500);
    QVERIFY(out.size() >= 500);
    double hi = -1e9, lo = 1e9;
    for (const auto& p : out) {
      hi = std::max(hi, p.v);
      lo = std::min(lo, p.v);
    }
    QCOMPARE(hi, 9.0);
    QCOMPARE(lo, -7.0);
    QCOMPARE(out.front().t, 0.0);
    QCOMPARE(out.back().t, t.back());
    QCOMPARE(out.back().v, v.back());
    for (std::size_t i = 1; i < out.size(); ++i)
      QVERIFY(out[i].t >= out[i - 1].t);  // still in time order
  }

  void fewSamplesPassThroughAndNanIsSkipped() {
    const std::vector<double> t{0, 1, 2, 3};
    const std::vector<double> v{1, std::nan(""), 3, 4};
    const auto out = decimateMinMax(
        0, t.size(), [&](std::size_t i) { return t[i]; }, [&](std::size_t i) { return v[i]; }, 0.0,
        3.0, 100);
    QCOMPARE(out.size(), std::size_t(3));
    QCOMPARE(out[1].v, 3.0);
  }
};

QTEST_GUILESS_MAIN(PlotDecimationTest)
#include "plot_decimation_test.moc"
