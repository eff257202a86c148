// The main window opens and closes on a real X server.
#include <QtTest/QtTest>

#include "sins/version.hpp"
#include "ui/main_window.hpp"

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void opensAndCloses() {
    sins::ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.windowTitle().contains(QString::fromUtf8(sins::kVersion)));
    QVERIFY(window.close());
    QVERIFY(!window.isVisible());
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
