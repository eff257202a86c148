#pragma once
// 3-D attitude: the board as a box with its body axes (x red, y green, z blue), rotated by
// C_b^n inside the navigation frame (grey axes), with the gravity vector (magenta) and the
// measured magnetic field (cyan) as unit arrows. Orbit with the left mouse button, zoom with the
// wheel. OpenGL 2.1 / ES2 shaders (see ColouredRenderer).
//
// The scene is rendered offscreen (an FBO on its own context) and shown as an image by a plain
// widget: a QOpenGLWidget would make the whole main window compose through OpenGL on every
// frame of every plot, which with software OpenGL (llvmpipe) costs more than all the plots. The
// scene is rendered only when it changed (new attitude, camera, size) and the view is visible.
#include <QImage>
#include <QWidget>

#include <array>
#include <memory>

#include "ui/gl/orbit_camera.hpp"
#include "ui/gl/overlay_labels.hpp"
#include "ui/model/fusion_frame.hpp"

namespace sins::ui {

class ColouredRenderer;
class OffscreenGl;

class AttitudeGlView : public QWidget {
  Q_OBJECT
 public:
  explicit AttitudeGlView(QWidget* parent = nullptr);
  ~AttitudeGlView() override;

  void setAttitude(const FusionFrame& frame);
  /// NED draws with +z down (camera up = -z); ENU and "initial" with +z up.
  void setNedFrame(bool ned);

  int framesRendered() const { return frames_rendered_; }
  bool rendererValid() const;
  /// The rendered scene (rendered now if it is out of date).
  QImage grabFramebuffer();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void sceneChanged();
  void renderScene();
  void drawScene();

  std::unique_ptr<OffscreenGl> gl_;
  std::unique_ptr<ColouredRenderer> renderer_;
  QImage image_;
  bool image_valid_ = false;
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
