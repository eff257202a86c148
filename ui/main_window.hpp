#pragma once
#include <QMainWindow>

namespace sins::ui {

/// The main window of SINS Studio: connection bar, live views and parameters.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace sins::ui
