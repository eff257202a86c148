// Every error path of the headless commands: one clear line on stderr, exit 1, and no output
// file left behind.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "tests/integration/headless_test_support.hpp"

namespace sins::headless::test {
namespace {

class HeadlessErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    ASSERT_TRUE(writeText(path("empty.csv"), ""));
    ASSERT_TRUE(writeText(path("wrong.csv"), "alpha,beta,gamma\n1,2,3\n4,5,6\n"));
    ASSERT_TRUE(writeText(path("header_only.csv"), "t,gx,gy,gz,ax,ay,az,mx,my,mz\n"));
    ASSERT_TRUE(writeText(path("garbage.bin"), QByteArray(5000, '\x7f')));
    // A little valid data, so that only the calibration file is wrong.
    QByteArray rows = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";
    for (int i = 0; i < 400; ++i)
      rows += QByteArray::number(i * 0.005) + ",0,0,0,0,0,9.80665,20,0,-40\n";
    ASSERT_TRUE(writeText(path("still.csv"), rows));
    ASSERT_TRUE(writeText(path("bad_cal.json"),
                          R"({"format": "sins-mag-calibration", "version": 1,
                              "soft_iron_W": [[1, 0, 0], [0, -1, 0]], "hard_iron_uT": "x"})"));
    ASSERT_TRUE(writeText(path("not_json.json"), "this is not JSON"));
  }
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

  /// Exit 1, exactly one stderr line naming the command, and none of `outputs` exists.
  void expectCleanError(const QStringList& args, const QStringList& outputs,
                        const char* must_mention = nullptr) {
    const RunResult r = runStudio(args);
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exit_code, 1) << args.join(' ').toStdString() << "\n" << r.err.toStdString();
    EXPECT_EQ(errorLines(r), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.startsWith(QStringLiteral("sins-studio ") + args.front() + ": "))
        << r.err.toStdString();
    if (must_mention) {
      EXPECT_TRUE(r.err.contains(QLatin1String(must_mention), Qt::CaseInsensitive))
          << r.err.toStdString();
    }
    for (const QString& o : outputs)
      EXPECT_FALSE(QFile::exists(o)) << o.toStdString() << " left behind";
    // The output layer's temporary files must be gone too.
    const QStringList left = QDir(dir_.path()).entryList({QStringLiteral("*.partial-*")});
    EXPECT_TRUE(left.isEmpty()) << left.join(' ').toStdString();
  }

  QTemporaryDir dir_;
};

TEST_F(HeadlessErrors, MissingInput) {
  expectCleanError({"calibrate", "--input", path("nope.csv"), "--out", path("cal.json")},
                   {path("cal.json")}, "no such file");
  expectCleanError(
      {"fuse", "--input", path("nope.csv"), "--out", path("t.csv"), "--summary", path("s.json")},
      {path("t.csv"), path("s.json")}, "no such file");
}

TEST_F(HeadlessErrors, EmptyFile) {
  expectCleanError({"calibrate", "--input", path("empty.csv"), "--out", path("cal.json")},
                   {path("cal.json")}, "empty");
  expectCleanError(
      {"fuse", "--input", path("empty.csv"), "--out", path("t.csv"), "--summary", path("s.json")},
      {path("t.csv"), path("s.json")}, "empty");
  expectCleanError({"fuse", "--input", path("header_only.csv"), "--out", path("t.csv")},
                   {path("t.csv")}, "no data rows");
}

TEST_F(HeadlessErrors, WrongColumnsAndGarbage) {
  expectCleanError({"calibrate", "--input", path("wrong.csv"), "--out", path("cal.json")},
                   {path("cal.json")}, "line 1");
  expectCleanError(
      {"fuse", "--input", path("wrong.csv"), "--out", path("t.csv"), "--summary", path("s.json")},
      {path("t.csv"), path("s.json")}, "line 1");
  expectCleanError({"fuse", "--input", path("garbage.bin"), "--out", path("t.csv")},
                   {path("t.csv")}, "unrecognised");
}

TEST_F(HeadlessErrors, CalibrationFileFailingValidation) {
  expectCleanError({"fuse", "--input", path("still.csv"), "--calibration", path("bad_cal.json"),
                    "--out", path("t.csv"), "--summary", path("s.json")},
                   {path("t.csv"), path("s.json")}, "invalid");
  expectCleanError({"fuse", "--input", path("still.csv"), "--calibration", path("not_json.json"),
                    "--out", path("t.csv")},
                   {path("t.csv")}, "calibration");
  expectCleanError({"fuse", "--input", path("still.csv"), "--calibration", path("none.json"),
                    "--out", path("t.csv")},
                   {path("t.csv")}, "no such file");
}

TEST_F(HeadlessErrors, BadArguments) {
  expectCleanError(
      {"fuse", "--input", path("still.csv"), "--mode", "kalman", "--out", path("t.csv")},
      {path("t.csv")}, "--mode");
  expectCleanError(
      {"fuse", "--input", path("still.csv"), "--frame", "ecef", "--out", path("t.csv")},
      {path("t.csv")}, "--frame");
  expectCleanError(
      {"fuse", "--input", path("still.csv"), "--profile", "ice rink", "--out", path("t.csv")},
      {path("t.csv")}, "profile");
  expectCleanError({"fuse", "--bogus"}, {}, "bogus");
  expectCleanError({"calibrate", "--input", path("still.csv")}, {}, "--out");
  expectCleanError(
      {"calibrate", "--input", path("still.csv"), "--out", path("cal.json"), "--model", "sphere"},
      {path("cal.json")}, "--model");
  expectCleanError({"monitor"}, {}, "--port");
  expectCleanError({"monitor", "--port", path("no_such_tty"), "--duration", "1", "--record",
                    path("rec.sinsrec")},
                   {path("rec.sinsrec")}, "cannot open");
  expectCleanError({"demo", "--seed", "minus one"}, {}, "--seed");
}

TEST_F(HeadlessErrors, UnwritableOutputLeavesNothing) {
  expectCleanError({"fuse", "--input", path("still.csv"), "--out", path("no_such_dir/t.csv")},
                   {path("no_such_dir/t.csv")}, "cannot write");
}

TEST(HeadlessHelp, EveryCommandHasHelp) {
  for (const char* command : {"calibrate", "fuse", "monitor", "demo", "characterize"}) {
    const RunResult r = runStudio({command, "--help"});
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_TRUE(
        r.out.contains(QStringLiteral("Usage: sins-studio --headless ") + QLatin1String(command)))
        << r.out.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString();
  }
  const RunResult unknown = runStudio({"teleport"});
  EXPECT_EQ(unknown.exit_code, 1);
}

}  // namespace
}  // namespace sins::headless::test
