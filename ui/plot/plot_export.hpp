#pragma once
// The one exporter of the plots: PNG (pixels as on screen), SVG (vector, for reports) and CSV
// (the data), plus the dialog that picks one by the file's suffix.
#include <QSize>
#include <QString>
#include <QStringList>

#include <functional>

class QPainter;
class QTextStream;
class QWidget;

namespace sins::ui::plot {

/// Each renders in memory and writes the file through io::writeFileAtomically: false with
/// `error` (the path, what failed, "the previous file is unchanged") when it cannot be written.
bool saveWidgetPng(QWidget* widget, const QString& path, QString* error = nullptr);
bool saveWidgetSvg(QWidget* widget, const QString& path, const QString& title,
                   QString* error = nullptr);
/// SVG of whatever `paint` draws on a canvas of `size` (vector: no cached pixmaps).
bool savePaintedSvg(const QSize& size, const QString& path, const QString& title,
                    const std::function<void(QPainter&)>& paint, QString* error = nullptr);
/// A CSV file: the header line (`columns` joined by commas), then whatever `rows` writes.
bool saveCsv(const QString& path, const QStringList& columns,
             const std::function<void(QTextStream&)>& rows, QString* error = nullptr);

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
/// Saves `target` to `path` by its suffix (png, svg, csv); a failure opens the error dialog
/// (ui/panels/error_dialog.hpp) with the reason. True when the file was written.
bool exportPlotTo(QWidget* parent, ExportTarget& target, const QString& path);

}  // namespace sins::ui::plot
