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
#include <optional>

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

/// Runs `save(path)` (what the user's export does, with its dialog; it returns whether the GUI
/// reports the file as saved) once where it can succeed, then for every fault with a file named
/// `name`: a folder there, a missing parent, a read-only folder, and a disk full before and
/// during the write. Each fault: not reported as saved, the error dialog naming the path with
/// the reason, the previous file byte-identical and no other file left.
inline void checkSaveFaults(const std::function<bool(const QString&)>& save, const QString& name) {
  const QByteArray previous = "previous " + name.toUtf8() + "\n";
  // `limit`: the file size limit (RLIMIT_FSIZE, SIGXFSZ ignored) during the save only, so the
  // dialog's screenshot is not cut short by it.
  auto expectRefused = [&](const QString& path, const QString& what, const QString& reason,
                           std::optional<rlim_t> limit = std::nullopt) {
    bool saved = true;
    if (limit) {
      sins::testfs::FileSizeLimit fsize(*limit);
      QVERIFY(fsize.ok());
      saved = save(path);
    } else {
      saved = save(path);
    }
    const QString text = takeErrorDialogText();
    std::printf("[save faults] %s: %s\n", qPrintable(what), qPrintable(text));
    QVERIFY2(!saved, qPrintable(what + ": reported as saved"));
    QVERIFY2(text.contains(QStringLiteral("cannot write '%1'").arg(path)),
             qPrintable(what + ": " + text));
    QVERIFY2(text.contains(reason), qPrintable(what + ": " + text));
  };
  QTemporaryDir dir;
  // Where it can be written: saved, no dialog; its size sets "during" below.
  const QString fine = dir.filePath(QStringLiteral("fine/") + name);
  QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("fine"))));
  QVERIFY2(save(fine), qPrintable(fine));
  QVERIFY(takeErrorDialogText().isEmpty());
  const qint64 size = QFileInfo(fine).size();
  QVERIFY2(size > 1, qPrintable(fine));
  // A folder where the file goes.
  const QString folder = dir.filePath(name);
  QVERIFY(QDir().mkpath(folder));
  expectRefused(folder, QStringLiteral("a folder"),
                QStringLiteral("it is a folder; the previous file is unchanged"));
  QVERIFY(QFileInfo(folder).isDir());
  // A missing parent.
  const QString orphan = dir.filePath(QStringLiteral("missing/") + name);
  expectRefused(orphan, QStringLiteral("missing parent"),
                QStringLiteral("No such file or directory; no file was created"));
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
      expectRefused(path, QStringLiteral("read-only folder"),
                    QStringLiteral("; the previous file is unchanged"));
      QCOMPARE(fileBytes(path), previous);
      QCOMPARE(QDir(ro).entryList(QDir::Files | QDir::Hidden), QStringList{name});
    } else {
      std::printf("[save faults] root without the right to mount: no read-only folder\n");
    }
    if (!disk.mounted())
      ::chmod(ro.toLocal8Bit().constData(), 0755);
  }
  // A disk full before the write, then one that fills during it (room for half the file), each
  // holding the previous file: a small tmpfs, and the file size limit (which also works where
  // mounting is not permitted, and cuts a file that fits one tmpfs page in the middle).
  for (const bool during : {false, true}) {
    const QString small =
        dir.filePath(during ? QStringLiteral("small_during") : QStringLiteral("small_before"));
    QVERIFY(QDir().mkpath(small));
    sins::testfs::SmallDisk disk(small.toStdString(), 1 << 20);
    const QString path = small + QLatin1Char('/') + name;
    QVERIFY(putBytes(path, previous));
    const std::uint64_t room = during ? std::uint64_t(size / 2) / 4096 * 4096 : 0;
    if (disk.mounted() && (!during || room > 0)) {
      QVERIFY(disk.fill(room));
      expectRefused(path, QStringLiteral("full tmpfs, %1 of %2 bytes left").arg(room).arg(size),
                    QStringLiteral("No space left on device; the previous file is unchanged"));
    } else {
      std::printf("[save faults] %s: %s\n", qPrintable(name),
                  disk.mounted() ? "the file fits one tmpfs page: during via RLIMIT_FSIZE only"
                                 : "no mount: RLIMIT_FSIZE only");
    }
    QFile::remove(small + QLatin1Char('/') + QLatin1String(sins::testfs::SmallDisk::fillerName()));
    const rlim_t limit = during ? rlim_t(size / 2) : 0;
    expectRefused(path, QStringLiteral("RLIMIT_FSIZE %1 of %2 bytes").arg(limit).arg(size),
                  QStringLiteral("write stopped at byte %1: File too large; the previous file "
                                 "is unchanged")
                      .arg(limit),
                  limit);
    QCOMPARE(fileBytes(path), previous);
    QCOMPARE(QDir(small).entryList(QDir::Files), QStringList{name});  // the filler is hidden
  }
}

}  // namespace sins::ui::test
