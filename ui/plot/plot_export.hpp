#pragma once
// Saving a plot widget as an image: PNG (pixels as on screen) or SVG (vector, for reports).
#include <QString>

class QWidget;

namespace sins::ui::plot {

/// Both return false and fill `error` when the file cannot be written.
bool saveWidgetPng(QWidget* widget, const QString& path, QString* error = nullptr);
bool saveWidgetSvg(QWidget* widget, const QString& path, const QString& title,
                   QString* error = nullptr);

/// Asks for a file name (remembering the folder) and saves PNG, SVG or CSV by its suffix.
/// `csv` writes the data; returns false on cancel or failure.
class ExportTarget {
 public:
  virtual ~ExportTarget() = default;
  virtual bool exportPng(const QString& path, QString* error) = 0;
  virtual bool exportSvg(const QString& path, QString* error) = 0;
  virtual bool exportCsv(const QString& path, QString* error) = 0;
};
void runExportDialog(QWidget* parent, ExportTarget& target, const QString& suggested_name);

}  // namespace sins::ui::plot
