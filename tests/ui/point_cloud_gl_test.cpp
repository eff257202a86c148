// The OpenGL views under Xvfb / Mesa llvmpipe: the point cloud draws 50,000 points with the
// coverage sphere, ellipsoid and cue arrow (checked on the framebuffer), and its frame rate is
// measured (reported, not asserted). The 3-D attitude view renders too.
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSignalSpy>
#include <QtTest/QtTest>

#include <cmath>
#include <random>

#include "gui_test_support.hpp"
#include "ui/gl/attitude_gl_view.hpp"
#include "ui/gl/point_cloud_view.hpp"

using namespace sins::ui;

namespace {

// Points on an offset, stretched ellipsoid like raw magnetometer data, with 100 fake cells
// (the index of the point modulo 100) and a Fibonacci sphere of cell centres.
MagPointBatch ellipsoidPoints(int n) {
  std::mt19937 rng(12345);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  MagPointBatch batch;
  for (int i = 0; i < n; ++i) {
    float x = normal(rng), y = normal(rng), z = normal(rng);
    const float r = std::sqrt(x * x + y * y + z * z);
    x /= r, y /= r, z /= r;
    batch.mag_sensor_uT.push_back({12.0f + 55.0f * x, -8.0f + 47.0f * y, 20.0f + 40.0f * z});
    batch.t_s.push_back(i * 0.01);
    batch.cell.push_back(i % 100);
    batch.excluded.push_back(false);
  }
  return batch;
}

CoverageState halfCovered() {
  CoverageState c;
  for (int i = 0; i < 100; ++i) {
    const float z = 1.0f - (2.0f * i + 1.0f) / 100.0f;
    const float r = std::sqrt(1.0f - z * z);
    const float phi = 2.39996323f * float(i);
    c.cell_centres.push_back({r * std::cos(phi), r * std::sin(phi), z});
    c.cell_fill.push_back(z > 0.0f ? 1.0f : 0.2f);
  }
  c.coverage_fraction = 0.5f;
  c.point_count = 50000;
  c.has_next_direction = true;
  c.next_direction_sensor = {0.0f, 0.0f, -1.0f};
  c.next_sentence = "Turn the board so that +Z points down.";
  return c;
}

int nonBackgroundPixels(const QImage& image, const QColor& background) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
              std::abs(c.blue() - background.blue()) >
          30)
        ++count;
    }
  return count;
}

}  // namespace

class PointCloudGlTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void rendersFiftyThousandPoints() {
    PointCloudView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.context() && view.context()->isValid());
    qInfo("GL: %s | %s",
          reinterpret_cast<const char*>(view.context()->functions()->glGetString(GL_RENDERER)),
          reinterpret_cast<const char*>(view.context()->functions()->glGetString(GL_VERSION)));
    const QImage empty = view.grabFramebuffer();
    const int empty_pixels = nonBackgroundPixels(empty, view.backgroundColour());

    view.appendPoints(ellipsoidPoints(50000));
    view.setCoverage(halfCovered());
    EllipsoidFit fit;
    fit.valid = true;
    fit.centre_uT = {12.0f, -8.0f, 20.0f};
    fit.shape = {55, 0, 0, 0, 47, 0, 0, 0, 40};
    fit.field_uT = 47.0f;
    view.setEllipsoid(fit);
    view.fitView();
    QCOMPARE(view.pointCount(), 50000);
    const QImage image = view.grabFramebuffer();
    QVERIFY(view.rendererValid());
    const int pixels = nonBackgroundPixels(image, view.backgroundColour());
    qInfo("non-background pixels: %d of %d (empty view: %d)", pixels,
          image.width() * image.height(), empty_pixels);
    QVERIFY(pixels > empty_pixels + 20000);
    test::screenshot(&view, QStringLiteral("point_cloud_50k"));

    // Frame rate: full repaints of the 50k-point scene, each waited for until it is on screen.
    QSignalSpy swapped(&view, &QOpenGLWidget::frameSwapped);
    const int frames = 60;
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < frames; ++i) {
      view.update();
      QVERIFY(swapped.wait(2000));
    }
    const double seconds = clock.nsecsElapsed() * 1e-9;
    qInfo("point cloud, 50000 points, 800x600: %.1f frames/s (%.1f ms per frame)", frames / seconds,
          1000.0 * seconds / frames);
    QVERIFY(view.framesRendered() >= frames);
  }

  void ringBufferWrapsAtCapacity() {
    PointCloudView view;
    view.resize(300, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.appendPoints(ellipsoidPoints(PointCloudView::kCapacity));
    view.appendPoints(ellipsoidPoints(1000));
    QCOMPARE(view.pointCount(), PointCloudView::kCapacity);
    QVERIFY(nonBackgroundPixels(view.grabFramebuffer(), view.backgroundColour()) > 1000);
  }

  void attitudeViewRenders() {
    AttitudeGlView view;
    view.resize(400, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setAttitude(test::syntheticFrame(3.0));
    const QImage image = view.grabFramebuffer();
    QVERIFY(view.rendererValid());
    QVERIFY(nonBackgroundPixels(image, QColor(247, 249, 250)) > 5000);
    test::screenshot(&view, QStringLiteral("attitude_3d"));
  }
};

QTEST_MAIN(PointCloudGlTest)
#include "point_cloud_gl_test.moc"
