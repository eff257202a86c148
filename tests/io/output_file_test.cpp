// io::OutputFile / io::OutputTransaction against real faults: a folder, a read-only folder, a
// missing parent, a full tmpfs (or the file size limit), a rename that fails half way.
#include "io/file/output_file.hpp"
#include "io/file/output_transaction.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/small_disk.hpp"

namespace sins::io {
namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<absent>");
}

bool put(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QStringList listing(const QString& dir) {
  return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

TEST(OutputFile, TargetIsUntouchedUntilCommitThenHoldsTheWholeNewFile) {
  QTemporaryDir dir;
  const QString path = dir.filePath("out.txt");
  ASSERT_TRUE(put(path, "previous"));
  {
    OutputFile f(path);
    ASSERT_TRUE(f.open()) << f.error();
    EXPECT_TRUE(f.temporaryPath().startsWith(path + ".partial-"));
    EXPECT_TRUE(f.write(std::string(3u << 20, 'x')));  // more than one block
    EXPECT_EQ(readAll(path), QByteArray("previous"));
    ASSERT_TRUE(f.commit()) << f.error();
  }
  EXPECT_EQ(readAll(path), QByteArray(3 << 20, 'x'));
  EXPECT_EQ(listing(dir.path()), QStringList{"out.txt"});
  {
    OutputFile dropped(path);
    ASSERT_TRUE(dropped.open());
    dropped.write("never committed");
  }  // destroyed uncommitted
  EXPECT_EQ(readAll(path).size(), 3 << 20);
  EXPECT_EQ(listing(dir.path()), QStringList{"out.txt"});
}

TEST(OutputFile, ALinkToAFileIsWrittenThroughAndStaysALink) {
  QTemporaryDir dir;
  ASSERT_TRUE(QDir(dir.path()).mkdir("real"));
  const QString real = dir.filePath("real/cal.json"), link = dir.filePath("cal.json");
  ASSERT_TRUE(put(real, "previous"));
  ASSERT_TRUE(QFile::link(real, link));
  ASSERT_EQ(writeFileAtomically(link, "new"), "");
  EXPECT_TRUE(QFileInfo(link).isSymLink());
  EXPECT_EQ(readAll(real), QByteArray("new"));
  EXPECT_EQ(listing(dir.path()), (QStringList{"cal.json", "real"}));
  EXPECT_EQ(listing(dir.filePath("real")), QStringList{"cal.json"});
  // A failed write through the link: the file it names is unchanged, nothing is left beside it.
  {
    sins::testfs::FileSizeLimit limit(1);
    ASSERT_TRUE(limit.ok());
    const std::string e = writeFileAtomically(link, "longer than one byte");
    EXPECT_NE(e.find("cannot write '" + link.toStdString() + "'"), std::string::npos) << e;
  }
  EXPECT_EQ(readAll(real), QByteArray("new"));
  EXPECT_EQ(listing(dir.filePath("real")), QStringList{"cal.json"});
}

TEST(OutputFile, FolderMissingParentAndDeviceFailAtOpenWithThePathAndTheReason) {
  QTemporaryDir dir;
  ASSERT_TRUE(QDir(dir.path()).mkdir("a_folder"));
  const std::string folder = writeFileAtomically(dir.filePath("a_folder"), "x");
  EXPECT_EQ(folder, "cannot write '" + dir.filePath("a_folder").toStdString() +
                        "': it is a folder; the previous file is unchanged");
  const QString missing = dir.filePath("missing/x.json");
  EXPECT_EQ(writeFileAtomically(missing, "x"),
            "cannot write '" + missing.toStdString() + "': cannot create a file in '" +
                dir.filePath("missing").toStdString() +
                "': No such file or directory; no file was created");
  EXPECT_EQ(writeFileAtomically("/dev/null", "x"),
            "cannot write '/dev/null': it is not a regular file; the previous file is unchanged");
  EXPECT_EQ(listing(dir.path()), QStringList{"a_folder"});
}

TEST(OutputFile, ReadOnlyFolderKeepsThePreviousFile) {
  QTemporaryDir dir;
  const QString ro = dir.filePath("ro");
  ASSERT_TRUE(QDir(dir.path()).mkdir("ro"));
  testfs::SmallDisk disk(ro.toStdString(), 1 << 20);
  ASSERT_TRUE(put(ro + "/cal.json", "previous"));
  if (disk.mounted()) {
    ASSERT_TRUE(disk.setReadOnly(true));
  } else if (geteuid() != 0) {
    ASSERT_EQ(::chmod(ro.toLocal8Bit().constData(), 0555), 0);
  } else {
    GTEST_SKIP() << "root without the right to mount: no read-only folder (" << disk.whyNotMounted()
                 << ")";
  }
  const std::string e = writeFileAtomically(ro + "/cal.json", "new");
  EXPECT_NE(e.find("cannot write '" + ro.toStdString() + "/cal.json': cannot create a file in '"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(disk.mounted() ? "Read-only file system" : "Permission denied"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("; the previous file is unchanged"), std::string::npos) << e;
  EXPECT_EQ(readAll(ro + "/cal.json"), QByteArray("previous"));
  if (!disk.mounted())
    ::chmod(ro.toLocal8Bit().constData(), 0755);
}

// Disk full before and during the write (tmpfs), or the file size limit where mounting is not
// permitted: the write is refused with the OS's reason and the byte reached, the previous file
// stays byte-identical and no temporary file is left.
TEST(OutputFile, FullDiskOrFileSizeLimitKeepsThePreviousFileAndLeavesNoPartialFile) {
  QTemporaryDir dir;
  const QString small = dir.filePath("small");
  ASSERT_TRUE(QDir(dir.path()).mkdir("small"));
  testfs::SmallDisk disk(small.toStdString(), 256 << 10);
  const QString path = small + "/track.csv";
  const QByteArray previous(10000, 'p');
  ASSERT_TRUE(put(path, previous));
  const std::string big(100000, 'n');
  for (const std::uint64_t room : {std::uint64_t{0}, std::uint64_t{40960}}) {
    std::string e;
    if (disk.mounted()) {
      std::printf("[output] small tmpfs, %llu bytes left\n", static_cast<unsigned long long>(room));
      ASSERT_TRUE(disk.fill(room));
      e = writeFileAtomically(path, big);
      ASSERT_TRUE(QFile::remove(small + "/" + testfs::SmallDisk::fillerName()));
    } else {
      std::printf("[output] no mount (%s): RLIMIT_FSIZE %llu bytes\n", disk.whyNotMounted().c_str(),
                  static_cast<unsigned long long>(room));
      testfs::FileSizeLimit limit(room);
      ASSERT_TRUE(limit.ok());
      e = writeFileAtomically(path, big);
    }
    const std::string reason = disk.mounted() ? "No space left on device" : "File too large";
    EXPECT_EQ(e.rfind("cannot write '" + path.toStdString() + "': write stopped at byte ", 0), 0u)
        << e;
    EXPECT_NE(e.find(": " + reason + "; the previous file is unchanged"), std::string::npos) << e;
    EXPECT_EQ(readAll(path), previous);
    EXPECT_EQ(listing(small), QStringList{"track.csv"});
  }
}

TEST(OutputTransaction, AnOutputThatCannotBeWrittenLeavesNoneOfTheNewFiles) {
  QTemporaryDir dir;
  const QString a = dir.filePath("a.json"), b = dir.filePath("b.h"), c = dir.filePath("c.ini");
  ASSERT_TRUE(put(a, "old a"));
  ASSERT_TRUE(QDir(dir.path()).mkdir("c.ini"));  // the third output is a folder
  OutputTransaction files;
  files.add(a).write("new a");
  files.add(b).write("new b");
  files.add(c).write("new c");
  EXPECT_FALSE(files.ok());
  EXPECT_FALSE(files.commit());
  EXPECT_EQ(files.error(), "cannot write '" + c.toStdString() +
                               "': it is a folder; the previous file is unchanged (no other "
                               "output was written either)");
  files.discard();
  EXPECT_EQ(readAll(a), QByteArray("old a"));
  EXPECT_EQ(listing(dir.path()), (QStringList{"a.json", "c.ini"}));
}

// A rename that fails after others succeeded (the last target became a folder after it was
// opened): the renamed ones are put back, so the whole set is still the previous one.
TEST(OutputTransaction, ARenameThatFailsPutsTheEarlierFilesBack) {
  QTemporaryDir dir;
  const QString a = dir.filePath("a.json"), b = dir.filePath("b.csv"), c = dir.filePath("c.json");
  ASSERT_TRUE(put(a, "old a"));
  ASSERT_TRUE(put(c, "old c"));
  OutputTransaction files;
  files.add(a).write("new a");
  files.add(b).write("new b");
  files.add(c).write("new c");
  ASSERT_TRUE(files.ok()) << files.error();
  ASSERT_TRUE(QFile::remove(c));
  ASSERT_TRUE(QDir(dir.path()).mkpath("c.json/inside"));  // rename(2) over it: EISDIR
  EXPECT_FALSE(files.commit());
  EXPECT_NE(files.error().find("cannot write '" + c.toStdString() + "': rename of '"),
            std::string::npos)
      << files.error();
  EXPECT_EQ(readAll(a), QByteArray("old a"));
  EXPECT_FALSE(QFile::exists(b));
  EXPECT_EQ(listing(dir.path()), (QStringList{"a.json", "c.json"}));
}

TEST(OutputTransaction, AllFilesAppearTogetherOnCommit) {
  QTemporaryDir dir;
  const QString a = dir.filePath("a.json"), b = dir.filePath("b.csv");
  ASSERT_TRUE(put(a, "old a"));
  OutputTransaction files;
  files.add(a).write("new a");
  files.add(b).write("new b");
  EXPECT_EQ(readAll(a), QByteArray("old a"));
  EXPECT_FALSE(QFile::exists(b));
  ASSERT_TRUE(files.commit()) << files.error();
  EXPECT_EQ(readAll(a), QByteArray("new a"));
  EXPECT_EQ(readAll(b), QByteArray("new b"));
  EXPECT_EQ(listing(dir.path()), (QStringList{"a.json", "b.csv"}));
}

}  // namespace
}  // namespace sins::io
