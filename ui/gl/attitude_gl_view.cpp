#include "ui/gl/attitude_gl_view.hpp"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>
#include <vector>

#include "ui/gl/coloured_renderer.hpp"

namespace sins::ui {
namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

QVector3D unit(const std::array<double, 3>& v) {
  const QVector3D q{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
  return q.length() > 1e-9f ? q.normalized() : QVector3D();
}

}  // namespace

// A context of its own on an offscreen surface, and a framebuffer of the view's size.
class OffscreenGl {
 public:
  OffscreenGl() {
    QSurfaceFormat format;
    format.setDepthBufferSize(24);
    context.setFormat(format);
    ok = context.create();
    surface.setFormat(context.format());
    surface.create();
    ok = ok && surface.isValid();
  }
  bool makeCurrent() { return ok && context.makeCurrent(&surface); }
  void doneCurrent() { context.doneCurrent(); }

  QOpenGLContext context;
  QOffscreenSurface surface;
  std::unique_ptr<QOpenGLFramebufferObject> fbo;
  bool ok = false;
};

AttitudeGlView::AttitudeGlView(QWidget* parent)
    : QWidget(parent),
      gl_(std::make_unique<OffscreenGl>()),
      renderer_(std::make_unique<ColouredRenderer>()) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  if (gl_->makeCurrent()) {
    renderer_->initialize();
    gl_->doneCurrent();
  }
  setMinimumSize(200, 200);
  camera_.setDistance(7.0f);
  caption_ = overlay_.addFixed(QColor(40, 40, 40), false);
  caption_->setText(tr("3-D attitude: no data"));
  overlay_.addFixed(QColor(100, 100, 100), true)
      ->setText(tr("body x / y / z: red / green / blue    g: magenta    B: cyan"));
  label_x_ = overlay_.addFloating(QStringLiteral("x_n"), QColor(90, 95, 100));
  label_y_ = overlay_.addFloating(QStringLiteral("y_n"), QColor(90, 95, 100));
  label_z_ = overlay_.addFloating(QStringLiteral("z_n"), QColor(90, 95, 100));
  setToolTip(
      tr("Drag to orbit, wheel to zoom.\nBody axes: x red, y green, z blue.\n"
         "Magenta: gravity, cyan: magnetic field (navigation frame)."));
}

AttitudeGlView::~AttitudeGlView() {
  if (gl_->makeCurrent()) {
    renderer_.reset();
    gl_->fbo.reset();
    gl_->doneCurrent();
  }
}

bool AttitudeGlView::rendererValid() const {
  return renderer_ && renderer_->isValid();
}

void AttitudeGlView::setAttitude(const FusionFrame& frame) {
  C_nav_body_ = frame.C_nav_body;
  gravity_nav_ = frame.gravity_nav_m_s2;
  field_nav_ = frame.mag_nav_uT;
  roll_deg_ = frame.roll_rad * kRadToDeg;
  pitch_deg_ = frame.pitch_rad * kRadToDeg;
  yaw_deg_ = frame.yaw_rad * kRadToDeg;
  has_frame_ = true;
  sceneChanged();
}

void AttitudeGlView::setNedFrame(bool ned) {
  camera_.setUp(ned ? QVector3D(0, 0, -1) : QVector3D(0, 0, 1));
  sceneChanged();
}

void AttitudeGlView::sceneChanged() {
  image_valid_ = false;
  update();  // paints (and renders) only if visible
}

void AttitudeGlView::renderScene() {
  const qreal dpr = devicePixelRatioF();
  const QSize size = (QSizeF(std::max(1, width()), std::max(1, height())) * dpr).toSize();
  if (!gl_->makeCurrent() || !renderer_ || !renderer_->isValid()) {
    image_ = QImage(size, QImage::Format_RGB32);
    image_.fill(QColor(247, 249, 250));
    image_valid_ = true;
    return;
  }
  if (!gl_->fbo || gl_->fbo->size() != size)
    gl_->fbo = std::make_unique<QOpenGLFramebufferObject>(
        size, QOpenGLFramebufferObject::CombinedDepthStencil);
  gl_->fbo->bind();
  gl_->context.functions()->glViewport(0, 0, size.width(), size.height());
  drawScene();
  image_ = gl_->fbo->toImage();
  image_.setDevicePixelRatio(dpr);
  gl_->fbo->release();
  gl_->doneCurrent();
  image_valid_ = true;
}

QImage AttitudeGlView::grabFramebuffer() {
  if (!image_valid_ || image_.size() != (QSizeF(size()) * devicePixelRatioF()).toSize())
    renderScene();
  return image_;
}

void AttitudeGlView::paintEvent(QPaintEvent*) {
  if (!image_valid_ || image_.size() != (QSizeF(size()) * devicePixelRatioF()).toSize())
    renderScene();
  QPainter painter(this);
  painter.drawImage(QPoint(0, 0), image_);
}

void AttitudeGlView::drawScene() {
  ++frames_rendered_;
  auto* f = gl_->context.functions();
  f->glClearColor(0.97f, 0.975f, 0.98f, 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  f->glEnable(GL_DEPTH_TEST);
  const QMatrix4x4 mvp =
      camera_.projection(float(width()) / float(std::max(1, height()))) * camera_.view();

  // Body-to-nav rotation as a 4x4 model matrix (C_b^n is row-major).
  const auto& c = C_nav_body_;
  const auto e = [&c](int i) { return static_cast<float>(c[std::size_t(i)]); };
  const QMatrix4x4 body{e(0), e(1), e(2), 0, e(3), e(4), e(5), 0, e(6), e(7), e(8), 0, 0, 0, 0, 1};

  std::vector<ColouredVertex> lines, triangles;
  // Navigation frame axes and a ground grid.
  const QVector3D grey(0.55f, 0.58f, 0.62f);
  for (int i = -3; i <= 3; ++i) {
    addLine(lines, QVector3D(float(i), -3, -1.2f), QVector3D(float(i), 3, -1.2f), grey * 1.4f);
    addLine(lines, QVector3D(-3, float(i), -1.2f), QVector3D(3, float(i), -1.2f), grey * 1.4f);
  }
  addLine(lines, QVector3D(0, 0, 0), QVector3D(2.6f, 0, 0), grey);
  addLine(lines, QVector3D(0, 0, 0), QVector3D(0, 2.6f, 0), grey);
  addLine(lines, QVector3D(0, 0, 0), QVector3D(0, 0, 2.6f), grey);

  // The board: a flat box 2 x 1.2 x 0.3 along the body axes, faces shaded by their normal.
  const QVector3D half(1.0f, 0.6f, 0.15f);
  const QVector3D light = QVector3D(0.3f, 0.5f, 1.0f).normalized();
  const QVector3D board(0.25f, 0.45f, 0.75f);
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      QVector3D n;
      n[axis] = float(sign);
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      QVector3D corner[4];
      const float s1[4] = {-1, 1, 1, -1}, s2[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        QVector3D p;
        p[axis] = float(sign) * half[axis];
        p[a1] = s1[k] * half[a1];
        p[a2] = s2[k] * half[a2];
        corner[k] = body.map(p);
      }
      const QVector3D n_nav = body.mapVector(n);
      const float shade = 0.45f + 0.55f * std::max(0.0f, QVector3D::dotProduct(n_nav, light));
      // The +z face a little lighter so "top" reads at a glance.
      const QVector3D colour = (axis == 2 && sign > 0) ? QVector3D(0.45f, 0.65f, 0.9f) : board;
      addTriangle(triangles, corner[0], corner[1], corner[2], colour * shade);
      addTriangle(triangles, corner[0], corner[2], corner[3], colour * shade);
    }
  }
  const QVector3D red(0.85f, 0.15f, 0.15f), green(0.15f, 0.65f, 0.2f), blue(0.15f, 0.35f, 0.9f);
  addArrow(lines, triangles, QVector3D(), body.mapVector(QVector3D(2.0f, 0, 0)), red);
  addArrow(lines, triangles, QVector3D(), body.mapVector(QVector3D(0, 1.6f, 0)), green);
  addArrow(lines, triangles, QVector3D(), body.mapVector(QVector3D(0, 0, 1.3f)), blue);
  const QVector3D g = unit(gravity_nav_);
  if (!g.isNull())
    addArrow(lines, triangles, QVector3D(), 1.8f * g, QVector3D(0.75f, 0.2f, 0.7f));
  const QVector3D b = unit(field_nav_);
  if (!b.isNull())
    addArrow(lines, triangles, QVector3D(), 1.8f * b, QVector3D(0.1f, 0.65f, 0.75f));

  renderer_->draw(GL_TRIANGLES, triangles, mvp);
  renderer_->draw(GL_LINES, lines, mvp);
  f->glDisable(GL_DEPTH_TEST);

  const auto project = [&](const QVector3D& p) {
    const QVector3D ndc = mvp.map(p);
    return QPointF((ndc.x() + 1.0) * 0.5 * width(), (1.0 - ndc.y()) * 0.5 * height());
  };
  overlay_.placeFloating(label_x_, project(QVector3D(2.85f, 0, 0)));
  overlay_.placeFloating(label_y_, project(QVector3D(0, 2.85f, 0)));
  overlay_.placeFloating(label_z_, project(QVector3D(0, 0, 2.85f)));
  const QString text = has_frame_ ? tr("roll %1°   pitch %2°   yaw %3°")
                                        .arg(roll_deg_, 0, 'f', 1)
                                        .arg(pitch_deg_, 0, 'f', 1)
                                        .arg(yaw_deg_, 0, 'f', 1)
                                  : tr("3-D attitude: no data");
  if (caption_->text() != text)
    caption_->setText(text);
}

void AttitudeGlView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  overlay_.layoutFixed();
  sceneChanged();
}

void AttitudeGlView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->position();
}

void AttitudeGlView::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() & Qt::LeftButton) {
    camera_.drag(event->position() - last_mouse_);
    last_mouse_ = event->position();
    sceneChanged();
  }
}

void AttitudeGlView::wheelEvent(QWheelEvent* event) {
  camera_.zoom(event->angleDelta().y());
  sceneChanged();
}

}  // namespace sins::ui
