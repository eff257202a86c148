#include "ui/calib/source_page.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include <optional>
#include <string>

#include "core/calib/axis_map.hpp"

namespace sins::ui {
namespace {

std::optional<Eigen::Matrix3d> axisMapOf(const QLineEdit* edit, std::string* error) {
  return calib::parseAxisMap(edit->text().trimmed().toStdString(), error);
}

}  // namespace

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
  axis_map_ = new QLineEdit(QStringLiteral("+x,+y,+z"), this);
  axis_map_->setObjectName(QStringLiteral("axisMap"));
  axis_map_->setToolTip(
      tr("How the magnetometer is mounted: for each IMU body axis x, y, z the magnetometer axis "
         "along it, with its sign (e.g. +y,-x,+z for a chip turned 90° about z). The capture "
         "checks it and measures the small rotation left."));
  axis_map_error_ = new QLabel(this);
  axis_map_error_->setObjectName(QStringLiteral("axisMapError"));
  axis_map_error_->setWordWrap(true);
  axis_map_error_->setStyleSheet(QStringLiteral("color:#c62828"));
  axis_map_error_->setVisible(false);
  connect(axis_map_, &QLineEdit::textChanged, this, [this] {
    std::string error;
    const bool ok = axisMapOf(axis_map_, &error).has_value();
    axis_map_error_->setText(ok ? QString() : QString::fromStdString(error));
    axis_map_error_->setVisible(!ok);
    emit completeChanged();
  });
  auto* form = new QFormLayout;
  form->addRow(tr("RM3100 cycle count"), cycle_count_);
  form->addRow(tr("Expected local field"), expected_field_);
  form->addRow(tr("Hold-still duration"), hold_);
  form->addRow(tr("Magnetometer axes (IMU x, y, z)"), axis_map_);
  form->addRow(QString(), axis_map_error_);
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
  std::string error;
  if (const auto map = axisMapOf(axis_map_, &error))
    s.axis_map_body_sensor = *map;
  return s;
}

bool SourcePage::isComplete() const {
  std::string error;
  return axisMapOf(axis_map_, &error).has_value();
}

}  // namespace sins::ui
