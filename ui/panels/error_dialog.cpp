#include "ui/panels/error_dialog.hpp"

#include <QMessageBox>

namespace sins::ui {

QMessageBox* showErrorDialog(QWidget* parent, const QString& title, const QString& message) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, parent);
  box->setObjectName(QStringLiteral("errorDialog"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  return box;
}

}  // namespace sins::ui
