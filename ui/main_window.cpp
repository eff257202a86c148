#include "ui/main_window.hpp"

#include <QLabel>
#include <QStatusBar>

#include "sins/version.hpp"

namespace sins::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(
      QStringLiteral("%1 %2").arg(QString::fromUtf8(kAppName), QString::fromUtf8(kVersion)));
  auto* placeholder = new QLabel(tr("No data source connected."), this);
  placeholder->setAlignment(Qt::AlignCenter);
  setCentralWidget(placeholder);
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
}

}  // namespace sins::ui
