#include "ui/calib/export_page.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "ui/panels/error_dialog.hpp"

namespace sins::ui {
namespace {

struct FormatInfo {
  const char* label;
  const char* filter;
  const char* file_name;
};

FormatInfo infoOf(CalibrationExportFormat format) {
  switch (format) {
    case CalibrationExportFormat::kJson:
      return {"JSON", "JSON (*.json)", "mag_calibration.json"};
    case CalibrationExportFormat::kCHeader:
      return {"C header", "C header (*.h)", "mag_calibration.h"};
    case CalibrationExportFormat::kIni:
      return {"INI", "INI (*.ini)", "mag_calibration.ini"};
  }
  return {"JSON", "JSON (*.json)", "mag_calibration.json"};
}

}  // namespace

ExportPage::ExportPage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("6. Export and apply"));
  setSubTitle(tr("Save the calibration, send it to the device, or use it in the live fusion."));
  auto* grid = new QGridLayout;
  int row = 0;
  for (auto format : {CalibrationExportFormat::kJson, CalibrationExportFormat::kCHeader,
                      CalibrationExportFormat::kIni}) {
    const FormatInfo info = infoOf(format);
    auto* button = new QPushButton(tr("Save as %1…").arg(QString::fromLatin1(info.label)), this);
    connect(button, &QPushButton::clicked, this, [this, format] { requestExport(format); });
    grid->addWidget(button, row++, 0);
  }
  auto* upload = new QPushButton(tr("Upload to the device (with read-back check)"), this);
  upload->setObjectName(QStringLiteral("uploadCalibration"));
  connect(upload, &QPushButton::clicked, this, &ExportPage::uploadRequested);
  auto* apply = new QPushButton(tr("Apply to the live fusion"), this);
  apply->setObjectName(QStringLiteral("applyCalibration"));
  connect(apply, &QPushButton::clicked, this, &ExportPage::applyRequested);
  grid->addWidget(upload, 0, 1);
  grid->addWidget(apply, 1, 1);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("exportStatus"));
  status_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(grid);
  layout->addWidget(status_);
  layout->addStretch(1);
  setFinalPage(true);
}

void ExportPage::requestExport(CalibrationExportFormat format, const QString& given_path) {
  const FormatInfo info = infoOf(format);
  QString path = given_path;
  if (path.isEmpty()) {
    QSettings settings;
    const QString folder = settings.value(QStringLiteral("calibration/exportFolder")).toString();
    path = QFileDialog::getSaveFileName(
        this, tr("Save the calibration"),
        folder + QLatin1Char('/') + QString::fromLatin1(info.file_name),
        QString::fromLatin1(info.filter));
    if (path.isEmpty())
      return;
    settings.setValue(QStringLiteral("calibration/exportFolder"), QFileInfo(path).absolutePath());
  }
  emit exportRequested(format, path);
}

void ExportPage::setExportResult(bool ok, const QString& message) {
  status_->setText(QStringLiteral("<span style='color:%1'>%2</span>")
                       .arg(ok ? QStringLiteral("#2e7d32") : QStringLiteral("#c62828"),
                            message.toHtmlEscaped()));
  if (!ok)  // nothing may look saved (or uploaded) that was not
    showErrorDialog(this, tr("Calibration not exported"), message);
}

QString ExportPage::statusText() const {
  return status_->text();
}

}  // namespace sins::ui
