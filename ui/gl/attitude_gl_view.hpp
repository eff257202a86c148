#pragma once
// 3-D attitude: the board as a box with its body axes (x red, y green, z blue), rotated by
// C_b^n inside the navigation frame (grey axes), with the gravity vector (magenta) and the
// measured magnetic field (cyan) as unit arrows. Orbit with the left mouse button, zoom with the
// wheel. OpenGL 2.1 / ES2 shaders (see ColouredRenderer).
#include <QOpenGLWidget>

#include <array>
#include <memory>

#include "ui/gl/orbit_camera.hpp"
#include "ui/gl/overlay_labels.hpp"
#include "ui/model/fusion_frame.hpp"

namespace sins::ui {

class ColouredRenderer;

class AttitudeGlView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit AttitudeGlView(QWidget* parent = nullptr);
  ~AttitudeGlView() override;

  void setAttitude(const FusionFrame& frame);
  /// NED draws with +z down (camera up = -z); ENU and "initial" with +z up.
  void setNedFrame(bool ned);

  int framesRendered() const { return frames_rendered_; }
  bool rendererValid() const;

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeGL(int w, int h) override;

 private:
  std::unique_ptr<ColouredRenderer> renderer_;
  OrbitCamera camera_;
  std::array<double, 9> C_nav_body_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> gravity_nav_{0, 0, -1};
  std::array<double, 3> field_nav_{0, 0, 0};
  double roll_deg_ = 0, pitch_deg_ = 0, yaw_deg_ = 0;
  bool has_frame_ = false;
  QPointF last_mouse_;
  int frames_rendered_ = 0;
  OverlayLabels overlay_{this};
  QLabel* caption_ = nullptr;
  int label_x_ = 0, label_y_ = 0, label_z_ = 0;
};

}  // namespace sins::ui
