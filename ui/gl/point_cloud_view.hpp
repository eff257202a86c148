#pragma once
// Live 3-D cloud of raw magnetometer points for the calibration wizard.
//
// Points live in one vertex buffer of kCapacity points (200,000; 24 bytes each, 4.8 MB),
// filled as a ring: new points are uploaded with glBufferSubData once per frame, so drawing
// tens of thousands of points is one glDrawArrays. Overlays: sensor axes, an optional
// wireframe ellipsoid (the fit), the coverage sphere with its cells lit as they fill, and an
// arrow "point here next". Orbit with the left mouse button, zoom with the wheel.
#include <QOpenGLBuffer>
#include <QOpenGLWidget>

#include <array>
#include <memory>
#include <vector>

#include "ui/gl/coloured_renderer.hpp"
#include "ui/gl/orbit_camera.hpp"
#include "ui/gl/overlay_labels.hpp"
#include "ui/model/mag_point_batch.hpp"

namespace sins::ui {

class PointCloudView : public QOpenGLWidget {
  Q_OBJECT
 public:
  static constexpr int kCapacity = 200000;
  enum class ColourMode { kCell, kTime };

  explicit PointCloudView(QWidget* parent = nullptr);
  ~PointCloudView() override;

  void appendPoints(const MagPointBatch& batch);
  void clearPoints();
  void setColourMode(ColourMode mode);
  void setCoverage(const CoverageState& coverage);
  void setEllipsoid(const EllipsoidFit& fit);  ///< invalid fit hides the wireframe
  void setShowCoverage(bool show);
  void setShowEllipsoid(bool show);
  void setCaption(const QString& caption);
  /// Re-centres and re-scales the camera on the points.
  void fitView();

  int pointCount() const { return static_cast<int>(points_.size()); }
  int framesRendered() const { return frames_rendered_; }
  bool rendererValid() const { return renderer_.isValid(); }
  QColor backgroundColour() const { return QColor(24, 27, 33); }

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeGL(int w, int h) override;

 private:
  struct PointInfo {
    double t_s;
    int cell;
    bool excluded;
  };
  ColouredVertex colourOf(const std::array<float, 3>& p, const PointInfo& info) const;
  void recolourAll();
  void uploadPending();
  void buildOverlay(std::vector<ColouredVertex>& lines, std::vector<ColouredVertex>& triangles,
                    std::vector<ColouredVertex>& cells) const;
  QVector3D sphereCentre() const;
  float sphereRadius() const;

  ColouredRenderer renderer_;
  QOpenGLBuffer vbo_{QOpenGLBuffer::VertexBuffer};
  OrbitCamera camera_;
  // CPU mirror (ring, same indexing as the VBO) so colours can change without the source.
  std::vector<ColouredVertex> points_;
  std::vector<PointInfo> info_;
  std::size_t ring_next_ = 0;                    // next slot once the ring is full
  std::size_t dirty_begin_ = 0, dirty_end_ = 0;  // slots to upload, [begin, end)
  bool upload_all_ = false;
  double first_t_ = 0.0;
  bool has_first_t_ = false;
  ColourMode colour_mode_ = ColourMode::kCell;
  CoverageState coverage_;
  EllipsoidFit fit_;
  bool show_coverage_ = true;
  bool show_ellipsoid_ = true;
  QString caption_;
  QVector3D sum_{0, 0, 0};  // running sums for the centroid and mean radius
  double sum_norm_ = 0.0;
  QPointF last_mouse_;
  int frames_rendered_ = 0;
  OverlayLabels overlay_{this};
  QLabel* caption_label_ = nullptr;
  int label_x_ = 0, label_y_ = 0, label_z_ = 0;
};

}  // namespace sins::ui
