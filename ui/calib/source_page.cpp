#include "ui/calib/source_page.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace sins::ui {

SourcePage::SourcePage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("1. Sensor settings"));
  setSubTitle(tr("The data come from the source chosen in the main window's connection bar."));
  cycle_count_ = new QComboBox(this);
  cycle_count_->setObjectName(QStringLiteral("cycleCount"));
  for (int c : {50, 100, 200, 400})
    cycle_count_->addItem(tr("%1 cycles").arg(c), c);
  cycle_count_->setCurrentIndex(2);
  cycle_count_->setToolTip(tr("RM3100 cycle count: more cycles, finer resolution, lower rate"));
  expected_field_ = new QDoubleSpinBox(this);
  expected_field_->setObjectName(QStringLiteral("expectedField"));
  expected_field_->setRange(0.0, 100.0);
  expected_field_->setDecimals(1);
  expected_field_->setSuffix(QStringLiteral(" µT"));
  expected_field_->setSpecialValueText(tr("unknown"));
  expected_field_->setToolTip(
      tr("Local field magnitude (e.g. from a geomagnetic model); "
         "leave 'unknown' to scale to the fitted radius"));
  hold_ = new QDoubleSpinBox(this);
  hold_->setRange(1.0, 30.0);
  hold_->setValue(3.0);
  hold_->setSuffix(QStringLiteral(" s"));
  auto* form = new QFormLayout;
  form->addRow(tr("RM3100 cycle count"), cycle_count_);
  form->addRow(tr("Expected local field"), expected_field_);
  form->addRow(tr("Hold-still duration"), hold_);
  auto* help = new QLabel(
      tr("<p>Calibration removes the hard-iron offset and the soft-iron distortion of the "
         "magnetometer. You will:</p><ol><li>lay the board still for a few seconds,</li>"
         "<li>turn it slowly through every orientation while the sphere on screen fills,</li>"
         "<li>check the result and export it.</li></ol>"
         "<p>Keep away from steel, magnets and running motors while you capture.</p>"),
      this);
  help->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(help);
  layout->addStretch(1);
}

CalibrationCaptureSettings SourcePage::settings() const {
  CalibrationCaptureSettings s;
  s.rm3100_cycle_count = cycle_count_->currentData().toInt();
  s.expected_field_uT = expected_field_->value();
  s.hold_still_s = hold_->value();
  return s;
}

}  // namespace sins::ui
