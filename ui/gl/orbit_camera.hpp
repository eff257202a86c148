#pragma once
// A camera orbiting a target: azimuth/elevation from mouse drags, distance from the wheel.
// Plain maths on QMatrix4x4; the GL views own one each.
#include <QMatrix4x4>
#include <QPointF>
#include <QVector3D>

namespace sins::ui {

class OrbitCamera {
 public:
  void setTarget(const QVector3D& target) { target_ = target; }
  void setDistance(float distance) { distance_ = distance; }
  float distance() const { return distance_; }
  /// World "up" (e.g. +z for ENU, -z for NED); azimuth turns about it.
  void setUp(const QVector3D& up) { up_ = up.normalized(); }
  void setAngles(float azimuth_deg, float elevation_deg);

  /// A drag by `delta` pixels: 0.4° per pixel, elevation clamped to ±89°.
  void drag(const QPointF& delta);
  /// One wheel notch (120 units) zooms by 12 %.
  void zoom(int wheel_delta);

  QMatrix4x4 view() const;
  QMatrix4x4 projection(float aspect) const;
  QVector3D eye() const;

 private:
  QVector3D target_{0, 0, 0};
  QVector3D up_{0, 0, 1};
  float azimuth_deg_ = 35.0f;
  float elevation_deg_ = 25.0f;
  float distance_ = 6.0f;
};

}  // namespace sins::ui
