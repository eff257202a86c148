#pragma once
// Trace colours used by every view: x red, y green, z blue (w black), as on the article's plots.
#include <QColor>

namespace sins::ui::palette {

inline QColor axisX() {
  return QColor(0xd6, 0x27, 0x28);
}
inline QColor axisY() {
  return QColor(0x2c, 0xa0, 0x2c);
}
inline QColor axisZ() {
  return QColor(0x1f, 0x77, 0xb4);
}
inline QColor scalar() {
  return QColor(0x30, 0x30, 0x30);
}
inline QColor baseline() {
  return QColor(0x8c, 0x56, 0x4b);
}
inline QColor zupt() {
  return QColor(0x9e, 0xc9, 0xe2);
}
inline QColor used() {
  return QColor(0x4c, 0xaf, 0x50);
}
inline QColor rejected() {
  return QColor(0xe5, 0x39, 0x35);
}
inline QColor dip() {
  return QColor(0x8e, 0x24, 0xaa);
}
inline QColor innovation() {
  return QColor(0xfb, 0x8c, 0x00);
}
inline QColor recovering() {
  return QColor(0x9e, 0x9e, 0x9e);
}
inline QColor suspended() {
  return QColor(0x5c, 0x6b, 0xc0);
}

}  // namespace sins::ui::palette
