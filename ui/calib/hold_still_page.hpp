#pragma once
// Wizard step 2: hold still; shows gyro bias, |a| against 1 g and the noise levels, and says
// plainly when the board was not still.
#include <QWizardPage>

#include "ui/model/mag_point_batch.hpp"

class QLabel;
class QPushButton;

namespace sins::ui {

class HoldStillPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit HoldStillPage(QWidget* parent = nullptr);
  bool isComplete() const override { return result_.still; }
  bool validatePage() override { return result_.still; }
  void setResult(const StillnessResult& result);
  void setRunning(bool running);
  QString resultText() const;

 signals:
  void startRequested();

 private:
  QPushButton* start_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* table_ = nullptr;
  StillnessResult result_;
};

}  // namespace sins::ui
