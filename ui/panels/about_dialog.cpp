#include "ui/panels/about_dialog.hpp"

#include <QMessageBox>
#include <QString>
#include <QWidget>
#include <QtGlobal>

#include "sins/version.hpp"

namespace sins::ui {

QString aboutText() {
  return QObject::tr(
             "<h3>%1 %2</h3>"
             "<p>Calibration and live monitoring of a strapdown inertial navigation "
             "system: ADIS16470 IMU and PNI RM3100 magnetometer.</p>"
             "<p>Version %2, built with Qt %3 (running on Qt %4).</p>")
      .arg(QString::fromUtf8(kAppName), QString::fromUtf8(kVersion), QStringLiteral(QT_VERSION_STR),
           QString::fromLatin1(qVersion()));
}

void showAboutDialog(QWidget* parent) {
  QMessageBox::about(parent, QObject::tr("About %1").arg(QString::fromUtf8(kAppName)), aboutText());
}

}  // namespace sins::ui
