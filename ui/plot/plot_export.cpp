#include "ui/plot/plot_export.hpp"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QSettings>
#include <QSvgGenerator>
#include <QTextStream>
#include <QWidget>

namespace sins::ui::plot {

bool saveWidgetPng(QWidget* widget, const QString& path, QString* error) {
  const QPixmap pixmap = widget->grab();
  if (pixmap.isNull() || !pixmap.save(path, "PNG")) {
    if (error)
      *error = QStringLiteral("could not write the PNG file '%1'").arg(path);
    return false;
  }
  return true;
}

bool saveWidgetSvg(QWidget* widget, const QString& path, const QString& title, QString* error) {
  return savePaintedSvg(
      widget->size(), path, title, [widget](QPainter& p) { widget->render(&p); }, error);
}

bool savePaintedSvg(const QSize& size, const QString& path, const QString& title,
                    const std::function<void(QPainter&)>& paint, QString* error) {
  QSvgGenerator generator;
  generator.setFileName(path);
  generator.setSize(size);
  generator.setViewBox(QRect(QPoint(0, 0), size));
  generator.setTitle(title);
  generator.setDescription(QStringLiteral("Exported from SINS Studio"));
  QPainter painter;
  if (!painter.begin(&generator)) {
    if (error)
      *error = QStringLiteral("could not write the SVG file '%1'").arg(path);
    return false;
  }
  paint(painter);
  painter.end();
  return QFileInfo(path).size() > 0;
}

bool saveCsv(const QString& path, const QStringList& columns,
             const std::function<void(QTextStream&)>& rows, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text | QIODevice::Truncate)) {
    if (error)
      *error = QStringLiteral("could not write '%1': %2").arg(path, file.errorString());
    return false;
  }
  QTextStream out(&file);
  out << columns.join(QLatin1Char(',')) << '\n';
  rows(out);
  out.flush();
  if (file.error() != QFileDevice::NoError) {
    if (error)
      *error = QStringLiteral("writing '%1' failed: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

void runExportDialog(QWidget* parent, ExportTarget& target, const QString& suggested_name) {
  QSettings settings;
  const QString folder = settings.value(QStringLiteral("export/folder")).toString();
  QString selected_filter;
  const QString path = QFileDialog::getSaveFileName(
      parent, QObject::tr("Export plot"), folder + QLatin1Char('/') + suggested_name,
      QObject::tr("PNG image (*.png);;SVG vector image (*.svg);;CSV data (*.csv)"),
      &selected_filter);
  if (path.isEmpty())
    return;
  settings.setValue(QStringLiteral("export/folder"), QFileInfo(path).absolutePath());
  QString error;
  bool ok = false;
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("svg"))
    ok = target.exportSvg(path, &error);
  else if (suffix == QLatin1String("csv"))
    ok = target.exportCsv(path, &error);
  else
    ok = target.exportPng(path, &error);
  if (!ok)
    QMessageBox::warning(parent, QObject::tr("Export failed"), error);
}

}  // namespace sins::ui::plot
