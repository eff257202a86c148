#include "ui/plot/plot_export.hpp"

#include <QBuffer>
#include <QFileDialog>
#include <QFileInfo>
#include <QPainter>
#include <QPixmap>
#include <QSettings>
#include <QSvgGenerator>
#include <QTextStream>
#include <QWidget>

#include "io/file/output_file.hpp"
#include "ui/panels/error_dialog.hpp"

namespace sins::ui::plot {

namespace {

bool saveBytes(const QString& path, const QByteArray& bytes, QString* error) {
  const std::string e = io::writeFileAtomically(
      path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  if (!e.empty() && error)
    *error = QString::fromStdString(e);
  return e.empty();
}

}  // namespace

bool saveWidgetPng(QWidget* widget, const QString& path, QString* error) {
  const QPixmap pixmap = widget->grab();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  if (pixmap.isNull() || !buffer.open(QIODevice::WriteOnly) || !pixmap.save(&buffer, "PNG")) {
    if (error)
      *error = QStringLiteral("could not render the plot as PNG for '%1'").arg(path);
    return false;
  }
  return saveBytes(path, bytes, error);
}

bool saveWidgetSvg(QWidget* widget, const QString& path, const QString& title, QString* error) {
  return savePaintedSvg(
      widget->size(), path, title, [widget](QPainter& p) { widget->render(&p); }, error);
}

bool savePaintedSvg(const QSize& size, const QString& path, const QString& title,
                    const std::function<void(QPainter&)>& paint, QString* error) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator generator;
  generator.setOutputDevice(&buffer);
  generator.setSize(size);
  generator.setViewBox(QRect(QPoint(0, 0), size));
  generator.setTitle(title);
  generator.setDescription(QStringLiteral("Exported from SINS Studio"));
  QPainter painter;
  if (!painter.begin(&generator)) {
    if (error)
      *error = QStringLiteral("could not render the plot as SVG for '%1'").arg(path);
    return false;
  }
  paint(painter);
  painter.end();
  return saveBytes(path, bytes, error);
}

bool saveCsv(const QString& path, const QStringList& columns,
             const std::function<void(QTextStream&)>& rows, QString* error) {
  QByteArray bytes;
  {
    QTextStream out(&bytes, QIODevice::WriteOnly);
    out << columns.join(QLatin1Char(',')) << '\n';
    rows(out);
  }
  return saveBytes(path, bytes, error);
}

bool exportPlotTo(QWidget* parent, ExportTarget& target, const QString& path) {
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
    showErrorDialog(parent, QObject::tr("Export failed"), error);
  return ok;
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
  exportPlotTo(parent, target, path);
}

}  // namespace sins::ui::plot
