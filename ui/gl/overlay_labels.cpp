#include "ui/gl/overlay_labels.hpp"

#include <cmath>

namespace sins::ui {

QLabel* OverlayLabels::make(const QColor& colour) {
  auto* label = new QLabel(host_);
  label->setAttribute(Qt::WA_TransparentForMouseEvents);
  label->setStyleSheet(QStringLiteral("color:%1;background:transparent").arg(colour.name()));
  QFont font = label->font();
  font.setPointSizeF(9.0);
  label->setFont(font);
  label->show();
  return label;
}

QLabel* OverlayLabels::addFixed(const QColor& colour, bool bottom) {
  QLabel* label = make(colour);
  (bottom ? bottom_ : top_).push_back(label);
  return label;
}

int OverlayLabels::addFloating(const QString& text, const QColor& colour) {
  QLabel* label = make(colour);
  label->setText(text);
  label->adjustSize();
  floating_.push_back(label);
  return static_cast<int>(floating_.size()) - 1;
}

void OverlayLabels::placeFloating(int index, const QPointF& position) {
  QLabel* label = floating_[std::size_t(index)];
  const QPoint target = position.toPoint() - QPoint(label->width() / 2, label->height() / 2);
  if ((target - label->pos()).manhattanLength() >= 1)
    label->move(target);
}

void OverlayLabels::layoutFixed() {
  int y = 4;
  for (QLabel* l : top_) {
    l->setFixedWidth(std::max(10, host_->width() - 12));
    l->adjustSize();
    l->move(6, y);
    y += l->height();
  }
  y = host_->height() - 4;
  for (QLabel* l : bottom_) {
    l->setFixedWidth(std::max(10, host_->width() - 12));
    l->adjustSize();
    y -= l->height();
    l->move(6, y);
  }
}

}  // namespace sins::ui
