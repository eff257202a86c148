#pragma once
// Wizard step 1: sensor settings for the capture.
#include <QWizardPage>

#include "ui/calib/capture_settings.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace sins::ui {

class SourcePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit SourcePage(QWidget* parent = nullptr);
  CalibrationCaptureSettings settings() const;
  /// False while the axis map field does not hold a signed axis permutation.
  bool isComplete() const override;

 private:
  QComboBox* cycle_count_ = nullptr;
  QDoubleSpinBox* expected_field_ = nullptr;
  QDoubleSpinBox* hold_ = nullptr;
  QLineEdit* axis_map_ = nullptr;
  QLabel* axis_map_error_ = nullptr;
};

}  // namespace sins::ui
