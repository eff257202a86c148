#pragma once
// A GUI save under real faults (header only: every .cpp in tests/ui is its own executable): a
// folder where the file goes, a missing parent, a read-only folder and a full disk (a small
// tmpfs; RLIMIT_FSIZE with SIGXFSZ ignored where mounting is not permitted). Each time the
// error dialog (ui/panels/error_dialog.hpp) must be open with the reason and the previous file
// must be byte-identical.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

#include "gui_test_support.hpp"
#include "support/small_disk.hpp"

namespace sins::ui::test {

/// The text of the open error dialog (empty if none), which is then closed.
inline QString takeErrorDialogText() {
  QString text;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    auto* box = qobject_cast<QMessageBox*>(w);
    if (box && box->objectName() == QLatin1String("errorDialog") && box->isVisible()) {
      text = box->text();
      screenshot(box, QStringLiteral("error_dialog"));
      box->close();
    }
  }
  QCoreApplication::processEvents();
  return text;
}

inline QByteArray fileBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<absent>");
}

inline bool putBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

/// Runs `save(path)` (what the user's export does, with its dialog) for every fault with a file
/// named `name`; `reason` is appended to what the dialog must say for each.
inline void checkSaveFaults(const std::function<void(const QString&)>& save, const QString& name) {
  const QByteArray previous = "previous " + name.toUtf8() + "\n";
  auto expectRefused = [&](const QString& path, const QString& what, const char* reason) {
    save(path);
    const QString text = takeErrorDialogText();
    std::printf("[save faults] %s: %s\n", qPrintable(what), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("cannot write '%1'").arg(path)),
             qPrintable(what + ": " + text));
    QVERIFY2(text.contains(QLatin1String(reason)), qPrintable(what + ": " + text));
  };
  QTemporaryDir dir;
  // A folder where the file goes.
  const QString folder = dir.filePath(name);
  QVERIFY(QDir().mkpath(folder));
  expectRefused(folder, QStringLiteral("a folder"),
                "it is a folder; the previous file is unchanged");
  QVERIFY(QFileInfo(folder).isDir());
  // A missing parent.
  const QString orphan = dir.filePath(QStringLiteral("missing/") + name);
  expectRefused(orphan, QStringLiteral("missing parent"),
                "No such file or directory; no file was created");
  QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("missing"))));
  // A read-only folder holding the previous file.
  {
    const QString ro = dir.filePath(QStringLiteral("ro"));
    QVERIFY(QDir().mkpath(ro));
    sins::testfs::SmallDisk disk(ro.toStdString(), 1 << 20);
    const QString path = ro + QLatin1Char('/') + name;
    QVERIFY(putBytes(path, previous));
    if (disk.mounted())
      QVERIFY(disk.setReadOnly(true));
    else if (geteuid() != 0)
      QCOMPARE(::chmod(ro.toLocal8Bit().constData(), 0555), 0);
    if (disk.mounted() || geteuid() != 0) {
      expectRefused(path, QStringLiteral("read-only folder"), "; the previous file is unchanged");
      QCOMPARE(fileBytes(path), previous);
      QCOMPARE(QDir(ro).entryList(QDir::Files | QDir::Hidden), QStringList{name});
    } else {
      std::printf("[save faults] root without the right to mount: no read-only folder\n");
    }
    if (!disk.mounted())
      ::chmod(ro.toLocal8Bit().constData(), 0755);
  }
  // A full disk holding the previous file.
  {
    const QString small = dir.filePath(QStringLiteral("small"));
    QVERIFY(QDir().mkpath(small));
    sins::testfs::SmallDisk disk(small.toStdString(), 1 << 20);
    const QString path = small + QLatin1Char('/') + name;
    QVERIFY(putBytes(path, previous));
    if (disk.mounted()) {
      QVERIFY(disk.fill(0));
      expectRefused(path, QStringLiteral("full tmpfs"),
                    "No space left on device; the previous file is unchanged");
    } else {
      sins::testfs::FileSizeLimit limit(0);
      QVERIFY(limit.ok());
      expectRefused(path, QStringLiteral("no mount, RLIMIT_FSIZE 0"),
                    "File too large; the previous file is unchanged");
    }
    QCOMPARE(fileBytes(path), previous);
    QCOMPARE(QDir(small).entryList(QDir::Files), QStringList{name});
  }
}

}  // namespace sins::ui::test
