#include "ui/gl/orbit_camera.hpp"

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace sins::ui {

void OrbitCamera::setAngles(float azimuth_deg, float elevation_deg) {
  azimuth_deg_ = azimuth_deg;
  elevation_deg_ = std::clamp(elevation_deg, -89.0f, 89.0f);
}

void OrbitCamera::drag(const QPointF& delta) {
  setAngles(azimuth_deg_ - 0.4f * float(delta.x()), elevation_deg_ + 0.4f * float(delta.y()));
}

void OrbitCamera::zoom(int wheel_delta) {
  distance_ *= std::pow(0.88f, float(wheel_delta) / 120.0f);
  distance_ = std::clamp(distance_, 1e-3f, 1e6f);
}

QVector3D OrbitCamera::eye() const {
  // Build an orthonormal basis around `up` so NED (up = -z) orbits just like ENU.
  QVector3D reference = std::abs(up_.x()) < 0.9f ? QVector3D(1, 0, 0) : QVector3D(0, 1, 0);
  const QVector3D e1 = (reference - QVector3D::dotProduct(reference, up_) * up_).normalized();
  const QVector3D e2 = QVector3D::crossProduct(up_, e1);
  const float az = qDegreesToRadians(azimuth_deg_);
  const float el = qDegreesToRadians(elevation_deg_);
  const QVector3D direction =
      std::cos(el) * (std::cos(az) * e1 + std::sin(az) * e2) + std::sin(el) * up_;
  return target_ + distance_ * direction;
}

QMatrix4x4 OrbitCamera::view() const {
  QMatrix4x4 m;
  m.lookAt(eye(), target_, up_);
  return m;
}

QMatrix4x4 OrbitCamera::projection(float aspect) const {
  QMatrix4x4 m;
  m.perspective(35.0f, std::max(aspect, 1e-3f), distance_ * 0.01f, distance_ * 10.0f);
  return m;
}

}  // namespace sins::ui
