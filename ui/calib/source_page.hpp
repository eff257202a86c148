#pragma once
// Wizard step 1: sensor settings for the capture.
#include <QWizardPage>

#include "ui/calib/capture_settings.hpp"

class QComboBox;
class QDoubleSpinBox;

namespace sins::ui {

class SourcePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit SourcePage(QWidget* parent = nullptr);
  CalibrationCaptureSettings settings() const;

 private:
  QComboBox* cycle_count_ = nullptr;
  QDoubleSpinBox* expected_field_ = nullptr;
  QDoubleSpinBox* hold_ = nullptr;
};

}  // namespace sins::ui
