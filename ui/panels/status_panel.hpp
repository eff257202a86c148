#pragma once
// Permanent status-bar fields: sensor rates, lost samples, CRC errors, worker CPU, UI redraw rate.
#include <QWidget>

#include "ui/model/link_status.hpp"

class QLabel;

namespace sins::ui {

class StatusPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StatusPanel(QWidget* parent = nullptr);
  void setLinkStatus(const LinkStatus& status);
  /// Plot redraws per second actually achieved by the UI.
  void setUiRate(double redraws_per_s);
  QString text() const;  ///< all fields, for tests and logs

 private:
  QLabel* field(const QString& tip);
  QLabel* imu_ = nullptr;
  QLabel* mag_ = nullptr;
  QLabel* lost_ = nullptr;
  QLabel* crc_ = nullptr;
  QLabel* cpu_ = nullptr;
  QLabel* ui_ = nullptr;
  QLabel* recording_ = nullptr;
};

}  // namespace sins::ui
