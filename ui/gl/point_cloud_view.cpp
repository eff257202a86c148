#include "ui/gl/point_cloud_view.hpp"

#include <QColor>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace sins::ui {
namespace {

QVector3D toVector(const std::array<float, 3>& p) {
  return QVector3D(p[0], p[1], p[2]);
}

QVector3D rgb(const QColor& c) {
  return QVector3D(float(c.redF()), float(c.greenF()), float(c.blueF()));
}

// Distinct hues for neighbouring cell indices (golden-ratio steps around the colour wheel).
QVector3D cellColour(int cell) {
  if (cell < 0)
    return QVector3D(0.8f, 0.8f, 0.8f);
  const double hue = std::fmod(cell * 0.61803398875, 1.0);
  return rgb(QColor::fromHsvF(float(hue), 0.65f, 1.0f));
}

// Blue (old) to yellow (new) over two minutes.
QVector3D timeColour(double age_fraction) {
  const float f = float(std::clamp(age_fraction, 0.0, 1.0));
  return QVector3D(0.2f + 0.8f * f, 0.35f + 0.55f * f, 0.95f - 0.75f * f);
}

constexpr double kTimeColourSpan_s = 120.0;

}  // namespace

PointCloudView::PointCloudView(QWidget* parent) : QOpenGLWidget(parent) {
  setMinimumSize(320, 260);
  points_.reserve(kCapacity);
  info_.reserve(kCapacity);
  camera_.setDistance(260.0f);
  caption_label_ = overlay_.addFixed(QColor(225, 228, 235), false);
  overlay_.addFixed(QColor(160, 165, 175), true)
      ->setText(tr("x red · y green · z blue · orange arrow: point here next · drag: orbit · "
                   "wheel: zoom"));
  label_x_ = overlay_.addFloating(QStringLiteral("+X"), QColor(240, 120, 120));
  label_y_ = overlay_.addFloating(QStringLiteral("+Y"), QColor(120, 225, 130));
  label_z_ = overlay_.addFloating(QStringLiteral("+Z"), QColor(130, 170, 255));
  setToolTip(
      tr("Raw magnetometer points in the sensor frame [µT].\n"
         "Drag to orbit, wheel to zoom."));
}

PointCloudView::~PointCloudView() {
  makeCurrent();
  vbo_.destroy();
  doneCurrent();
}

void PointCloudView::initializeGL() {
  renderer_.initialize();
  vbo_.create();
  vbo_.bind();
  vbo_.setUsagePattern(QOpenGLBuffer::DynamicDraw);
  vbo_.allocate(int(kCapacity * sizeof(ColouredVertex)));
  vbo_.release();
  upload_all_ = true;
}

ColouredVertex PointCloudView::colourOf(const std::array<float, 3>& p,
                                        const PointInfo& info) const {
  QVector3D c;
  if (info.excluded)
    c = QVector3D(0.45f, 0.45f, 0.45f);
  else if (colour_mode_ == ColourMode::kCell)
    c = cellColour(info.cell);
  else
    c = timeColour((info.t_s - first_t_) / kTimeColourSpan_s);
  return {p[0], p[1], p[2], c.x(), c.y(), c.z()};
}

void PointCloudView::appendPoints(const MagPointBatch& batch) {
  const std::size_t n = batch.mag_sensor_uT.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = batch.mag_sensor_uT[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      continue;
    const PointInfo info{i < batch.t_s.size() ? batch.t_s[i] : 0.0,
                         i < batch.cell.size() ? batch.cell[i] : -1,
                         i < batch.excluded.size() && batch.excluded[i]};
    if (!has_first_t_) {
      first_t_ = info.t_s;
      has_first_t_ = true;
    }
    const ColouredVertex v = colourOf(p, info);
    std::size_t slot;
    if (points_.size() < std::size_t(kCapacity)) {
      slot = points_.size();
      points_.push_back(v);
      info_.push_back(info);
    } else {
      slot = ring_next_;
      const QVector3D old(points_[slot].x, points_[slot].y, points_[slot].z);
      sum_ -= old;
      sum_norm_ -= old.length();
      points_[slot] = v;
      info_[slot] = info;
      ring_next_ = (ring_next_ + 1) % std::size_t(kCapacity);
      upload_all_ = upload_all_ || slot < dirty_begin_;  // wrapped: simplest to resend all
    }
    sum_ += toVector(p);
    sum_norm_ += toVector(p).length();
    if (dirty_begin_ == dirty_end_) {
      dirty_begin_ = slot;
      dirty_end_ = slot + 1;
    } else {
      dirty_begin_ = std::min(dirty_begin_, slot);
      dirty_end_ = std::max(dirty_end_, slot + 1);
    }
  }
  update();
}

void PointCloudView::clearPoints() {
  points_.clear();
  info_.clear();
  ring_next_ = 0;
  dirty_begin_ = dirty_end_ = 0;
  sum_ = QVector3D();
  sum_norm_ = 0.0;
  has_first_t_ = false;
  update();
}

void PointCloudView::recolourAll() {
  for (std::size_t i = 0; i < points_.size(); ++i)
    points_[i] = colourOf({points_[i].x, points_[i].y, points_[i].z}, info_[i]);
  upload_all_ = true;
  update();
}

void PointCloudView::setColourMode(ColourMode mode) {
  colour_mode_ = mode;
  recolourAll();
}

void PointCloudView::setCoverage(const CoverageState& coverage) {
  coverage_ = coverage;
  update();
}

void PointCloudView::setEllipsoid(const EllipsoidFit& fit) {
  fit_ = fit;
  update();
}

void PointCloudView::setShowCoverage(bool show) {
  show_coverage_ = show;
  update();
}

void PointCloudView::setShowEllipsoid(bool show) {
  show_ellipsoid_ = show;
  update();
}

void PointCloudView::setCaption(const QString& caption) {
  caption_ = caption;
  update();
}

QVector3D PointCloudView::sphereCentre() const {
  if (fit_.valid)
    return toVector(fit_.centre_uT);
  return points_.empty() ? QVector3D() : sum_ / float(points_.size());
}

float PointCloudView::sphereRadius() const {
  if (fit_.valid)
    return fit_.field_uT;
  if (points_.empty())
    return 50.0f;
  // Mean distance from the origin is a fair first guess before the centre is known.
  const float mean_norm = float(sum_norm_ / double(points_.size()));
  const float centroid = (sum_ / float(points_.size())).length();
  return std::max(5.0f, std::abs(mean_norm - centroid));
}

void PointCloudView::fitView() {
  camera_.setTarget(sphereCentre());
  camera_.setDistance(4.2f * sphereRadius());
  update();
}

void PointCloudView::uploadPending() {
  if (points_.empty())
    return;
  vbo_.bind();
  if (upload_all_) {
    vbo_.write(0, points_.data(), int(points_.size() * sizeof(ColouredVertex)));
  } else if (dirty_end_ > dirty_begin_) {
    vbo_.write(int(dirty_begin_ * sizeof(ColouredVertex)), points_.data() + dirty_begin_,
               int((dirty_end_ - dirty_begin_) * sizeof(ColouredVertex)));
  }
  vbo_.release();
  upload_all_ = false;
  dirty_begin_ = dirty_end_ = 0;
}

void PointCloudView::buildOverlay(std::vector<ColouredVertex>& lines,
                                  std::vector<ColouredVertex>& triangles,
                                  std::vector<ColouredVertex>& cells) const {
  const QVector3D c = sphereCentre();
  const float r = sphereRadius();
  // Sensor axes through the centre, 1.25 r long.
  addArrow(lines, triangles, c, c + QVector3D(1.25f * r, 0, 0), QVector3D(0.9f, 0.3f, 0.3f));
  addArrow(lines, triangles, c, c + QVector3D(0, 1.25f * r, 0), QVector3D(0.3f, 0.85f, 0.35f));
  addArrow(lines, triangles, c, c + QVector3D(0, 0, 1.25f * r), QVector3D(0.35f, 0.55f, 1.0f));

  if (show_ellipsoid_ && fit_.valid) {
    const auto& m = fit_.shape;
    const QVector3D centre = toVector(fit_.centre_uT);
    const auto onEllipsoid = [&](float lat, float lon) {
      const QVector3D u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                        std::sin(lat));
      return centre + QVector3D(m[0] * u.x() + m[1] * u.y() + m[2] * u.z(),
                                m[3] * u.x() + m[4] * u.y() + m[5] * u.z(),
                                m[6] * u.x() + m[7] * u.y() + m[8] * u.z());
    };
    const QVector3D wire(0.95f, 0.8f, 0.3f);
    constexpr int kRings = 9, kSegments = 48;
    constexpr float kPi = 3.14159265f;
    for (int i = 1; i < kRings; ++i) {
      const float lat = -kPi / 2 + kPi * float(i) / kRings;
      for (int k = 0; k < kSegments; ++k)
        addLine(lines, onEllipsoid(lat, 2 * kPi * float(k) / kSegments),
                onEllipsoid(lat, 2 * kPi * float(k + 1) / kSegments), wire);
    }
    for (int j = 0; j < 12; ++j) {
      const float lon = 2 * kPi * float(j) / 12;
      for (int k = 0; k < kSegments / 2; ++k)
        addLine(lines, onEllipsoid(-kPi / 2 + kPi * float(k) / (kSegments / 2), lon),
                onEllipsoid(-kPi / 2 + kPi * float(k + 1) / (kSegments / 2), lon), wire);
    }
  }

  if (show_coverage_ && !coverage_.cell_centres.empty()) {
    // Cells as discs on a sphere of 1.1 r: dim when empty, green as they fill.
    const float sphere = 1.18f * r;
    const float disc = sphere * 0.085f;  // small dots: the cloud stays visible through them
    for (std::size_t i = 0; i < coverage_.cell_centres.size(); ++i) {
      const QVector3D u = toVector(coverage_.cell_centres[i]).normalized();
      const float fill =
          i < coverage_.cell_fill.size() ? std::clamp(coverage_.cell_fill[i], 0.0f, 1.0f) : 0.0f;
      const QVector3D colour =
          QVector3D(0.28f, 0.3f, 0.34f) * (1.0f - fill) + QVector3D(0.2f, 0.85f, 0.35f) * fill;
      const QVector3D helper = std::abs(u.z()) < 0.9f ? QVector3D(0, 0, 1) : QVector3D(1, 0, 0);
      const QVector3D s = QVector3D::crossProduct(u, helper).normalized();
      const QVector3D t = QVector3D::crossProduct(u, s);
      const QVector3D centre = c + sphere * u;
      constexpr int kSides = 10;
      for (int k = 0; k < kSides; ++k) {
        const float a0 = 6.2831853f * float(k) / kSides, a1 = 6.2831853f * float(k + 1) / kSides;
        addTriangle(cells, centre, centre + disc * (std::cos(a0) * s + std::sin(a0) * t),
                    centre + disc * (std::cos(a1) * s + std::sin(a1) * t), colour);
      }
    }
    if (coverage_.has_next_direction) {
      const QVector3D u = toVector(coverage_.next_direction_sensor).normalized();
      addArrow(lines, triangles, c, c + 1.6f * r * u, QVector3D(1.0f, 0.55f, 0.1f));
    }
  }
}

void PointCloudView::paintGL() {
  ++frames_rendered_;
  auto* f = context()->functions();
  const QColor bg = backgroundColour();
  f->glClearColor(float(bg.redF()), float(bg.greenF()), float(bg.blueF()), 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!renderer_.isValid())
    return;
  f->glEnable(GL_DEPTH_TEST);
  uploadPending();
  const QMatrix4x4 mvp =
      camera_.projection(float(width()) / float(std::max(1, height()))) * camera_.view();
  std::vector<ColouredVertex> lines, triangles, cells;
  buildOverlay(lines, triangles, cells);
  renderer_.draw(GL_TRIANGLES, cells, mvp);
  renderer_.drawBuffer(vbo_, GL_POINTS, 0, int(points_.size()), mvp, 2.0f);
  renderer_.draw(GL_TRIANGLES, triangles, mvp);
  renderer_.draw(GL_LINES, lines, mvp);
  f->glDisable(GL_DEPTH_TEST);

  const QString head =
      caption_.isEmpty() ? tr("%1 points  (sensor frame, µT)").arg(points_.size()) : caption_;
  if (caption_label_->text() != head)
    caption_label_->setText(head);
  const auto project = [&](const QVector3D& p) {
    const QVector3D ndc = mvp.map(p);
    return QPointF((ndc.x() + 1.0) * 0.5 * width(), (1.0 - ndc.y()) * 0.5 * height());
  };
  const QVector3D c = sphereCentre();
  const float r = sphereRadius();
  overlay_.placeFloating(label_x_, project(c + QVector3D(1.4f * r, 0, 0)));
  overlay_.placeFloating(label_y_, project(c + QVector3D(0, 1.4f * r, 0)));
  overlay_.placeFloating(label_z_, project(c + QVector3D(0, 0, 1.4f * r)));
}

void PointCloudView::resizeGL(int, int) {
  overlay_.layoutFixed();
}

void PointCloudView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->position();
}

void PointCloudView::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() & Qt::LeftButton) {
    camera_.drag(event->position() - last_mouse_);
    last_mouse_ = event->position();
    update();
  }
}

void PointCloudView::wheelEvent(QWheelEvent* event) {
  camera_.zoom(event->angleDelta().y());
  update();
}

}  // namespace sins::ui
