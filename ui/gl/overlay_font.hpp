#pragma once
// The font for QPainter text drawn over the GL views. It must differ from every font Qt Charts
// lays out: Qt Charts keeps a static text item whose font engine would otherwise pick up an
// OpenGL glyph cache from our painter and crash when destroyed after the GL context at exit.
#include <QFont>

namespace sins::ui {

inline QFont glOverlayFont(double point_size) {
  QFont font(QStringLiteral("DejaVu Sans Mono"));
  font.setPointSizeF(point_size);
  font.setStyleStrategy(QFont::PreferAntialias);
  return font;
}

}  // namespace sins::ui
