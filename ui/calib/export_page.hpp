#pragma once
// Wizard step 6: export the calibration as JSON, a C header or INI (file dialogs remember the
// folder), upload it to the device with a read-back check, and apply it to the live fusion.
#include <QWizardPage>

class QLabel;
class QPushButton;

namespace sins::ui {

enum class CalibrationExportFormat { kJson, kCHeader, kIni };

class ExportPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit ExportPage(QWidget* parent = nullptr);
  /// The engine reports the outcome of an export / upload / apply.
  void setExportResult(bool ok, const QString& message);
  QString statusText() const;
  /// Asks for a path (remembering the folder) and emits exportRequested; public for tests.
  void requestExport(CalibrationExportFormat format, const QString& path = QString());

 signals:
  void exportRequested(sins::ui::CalibrationExportFormat format, const QString& path);
  void uploadRequested();
  void applyRequested();

 private:
  QLabel* status_ = nullptr;
};

}  // namespace sins::ui
