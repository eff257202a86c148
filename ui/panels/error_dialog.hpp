#pragma once
// The one way the GUI tells that something was not done (a failed export or save): a
// window-modal warning with the reason, shown without blocking the event loop (so the worker's
// signals keep arriving and tests can find it: object name "errorDialog").
#include <QString>

class QMessageBox;
class QWidget;

namespace sins::ui {

QMessageBox* showErrorDialog(QWidget* parent, const QString& title, const QString& message);

}  // namespace sins::ui
