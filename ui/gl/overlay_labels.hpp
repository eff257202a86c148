#pragma once
// Text over a QOpenGLWidget as child QLabels rather than QPainter-on-GL (which shares font
// engines and did not show up reliably on llvmpipe). Labels at projected 3-D
// points move only when they shift by a pixel or more, so there is no repaint loop.
#include <QLabel>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <vector>

namespace sins::ui {

class OverlayLabels {
 public:
  explicit OverlayLabels(QWidget* host) : host_(host) {}

  /// A fixed label at the top-left (caption) or bottom-left (legend).
  QLabel* addFixed(const QColor& colour, bool bottom);
  /// A label that follows a projected point; returns its index.
  int addFloating(const QString& text, const QColor& colour);
  void placeFloating(int index, const QPointF& position);
  void layoutFixed();

 private:
  QLabel* make(const QColor& colour);
  QWidget* host_;
  std::vector<QLabel*> top_, bottom_, floating_;
};

}  // namespace sins::ui
