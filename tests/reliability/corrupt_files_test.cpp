// Fault: a corrupt or truncated calibration, profile or noise-tuning file. Expected: the reader
// fails with a message that names the field (or the line / byte where the text broke off) and
// never returns half-read values; a failed write of a new calibration file leaves the previous
// file intact. (No in-memory holder of "the calibration in use" exists in io/ or core/ yet, so
// the holder side is the reader's contract: ok == false means nothing to apply.)
#include <QFile>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <csignal>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "core/analysis/noise_tuning.hpp"
#include "core/dr/profile.hpp"
#include "io/calib/mag_calibration_file.hpp"
#include "reliability_support.hpp"

namespace {

using namespace sins;

io::MagCalibrationRecord goodRecord() {
  io::MagCalibrationRecord rec;
  rec.calibration.hard_iron_uT = {12.5, -3.25, 40.0};
  rec.calibration.soft_iron_W << 1.02, 0.01, -0.005, 0.01, 0.98, 0.002, -0.005, 0.002, 1.0;
  rec.calibration.field_uT = 48.7;
  rec.accepted = true;
  rec.created_utc = "2026-12-13T04:00:00Z";
  rec.app_version = "0.1.0";
  return rec;
}

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos)
    text.replace(at, from.size(), to);
  return text;
}

TEST(CorruptFiles, CalibrationJsonWithABadFieldNamesTheField) {
  const std::string json = io::magCalibrationToJson(goodRecord());
  ASSERT_TRUE(io::magCalibrationFromJson(json).ok);

  const auto bad_hard_iron = io::magCalibrationFromJson(
      replaced(json, "\"hard_iron_uT\": [", "\"hard_iron_uT\": [\"x\", "));
  EXPECT_FALSE(bad_hard_iron.ok);
  EXPECT_NE(bad_hard_iron.error.find("hard_iron_uT"), std::string::npos) << bad_hard_iron.error;

  const auto bad_w =
      io::magCalibrationFromJson(replaced(json, "\"soft_iron_W\"", "\"soft_iron_X\""));
  EXPECT_FALSE(bad_w.ok);
  EXPECT_NE(bad_w.error.find("soft_iron_W"), std::string::npos) << bad_w.error;
}

TEST(CorruptFiles, TruncatedCalibrationJsonSaysWhereItBrokeOff) {
  const std::string json = io::magCalibrationToJson(goodRecord());
  for (std::size_t cut :
       {std::size_t{0}, std::size_t{1}, json.size() / 3, json.size() / 2, json.size() - 2}) {
    const auto r = io::magCalibrationFromJson(json.substr(0, cut));
    EXPECT_FALSE(r.ok) << "cut at " << cut;
    EXPECT_FALSE(r.error.empty());
  }
  const auto r = io::magCalibrationFromJson(json.substr(0, json.size() / 2));
  EXPECT_NE(r.error.find("byte"), std::string::npos) << r.error;
}

TEST(CorruptFiles, FailedWriteOfANewCalibrationLeavesThePreviousFileInUse) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("mag_calibration.json");
  io::MagCalibrationRecord previous = goodRecord();
  ASSERT_EQ(io::writeMagCalibrationJsonFile(path, previous), "");
  io::MagCalibrationRecord next = goodRecord();
  next.calibration.hard_iron_uT = {-1.0, -2.0, -3.0};

  // The new file is written in a child whose file size limit is too small for it.
  reliability::ChildProcess child;
  ASSERT_TRUE(child.start([&](int fd) {
    std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limit {};
    getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = 256;
    setrlimit(RLIMIT_FSIZE, &limit);
    reliability::report(fd, "error", io::writeMagCalibrationJsonFile(path, next));
    return 0;
  }));
  child.readAll();
  ASSERT_EQ(child.wait(), 0);
  const std::string error = child.value("error");
  EXPECT_EQ(error.rfind("cannot write '" + path.toStdString() + "': write stopped at byte ", 0), 0)
      << error;
  EXPECT_NE(error.find(": File too large; the previous file is unchanged"), std::string::npos)
      << error;
  std::cout << "calibration write error: " << error << "\n";

  const io::MagCalibrationFileResult now = io::readMagCalibrationJsonFile(path);
  ASSERT_TRUE(now.ok) << now.error;
  EXPECT_EQ(now.record.calibration.hard_iron_uT, previous.calibration.hard_iron_uT);
}

// Fuzz finding: the INI reader accepted any created_utc and huge sample counts (a UB cast), so a
// calibration read from INI could not be saved as JSON and read back.
TEST(CorruptFiles, CalibrationIniIsValidatedLikeJson) {
  const std::string ini = io::magCalibrationToIni(goodRecord());
  ASSERT_TRUE(io::magCalibrationFromIni(ini).ok) << io::magCalibrationFromIni(ini).error;

  const auto bad_date = io::magCalibrationFromIni(
      replaced(ini, "created_utc=2026-12-13T04:00:00Z", "created_utc=2026-12-13T04:00esla (uT),"));
  EXPECT_FALSE(bad_date.ok);
  EXPECT_NE(bad_date.error.find("created_utc"), std::string::npos) << bad_date.error;

  const auto huge =
      io::magCalibrationFromIni(replaced(ini, "sample_count=0", "sample_count=1e300"));
  EXPECT_FALSE(huge.ok);
  EXPECT_NE(huge.error.find("sample_count"), std::string::npos) << huge.error;

  const std::string json = io::magCalibrationToJson(goodRecord());
  const std::size_t at = json.find("\"sample_count\": ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = json.find_first_of(",\n}", at + 16);
  const auto huge_json =
      io::magCalibrationFromJson(json.substr(0, at) + "\"sample_count\": 1e300" + json.substr(end));
  EXPECT_FALSE(huge_json.ok);
  EXPECT_NE(huge_json.error.find("sample_count"), std::string::npos) << huge_json.error;
}

TEST(CorruptFiles, ProfileWithABadValueNamesTheKeyAndLine) {
  const std::string text = dr::formatProfile(dr::builtinProfiles().front());
  ASSERT_TRUE(dr::parseProfile(text).ok);
  const std::size_t key = text.find("\nacc_unchanged_duration_s");
  ASSERT_NE(key, std::string::npos);
  const std::size_t eol = text.find('\n', key + 1);
  const std::string corrupt =
      text.substr(0, key + 1) + "acc_unchanged_duration_s = fast" + text.substr(eol);
  const auto r = dr::parseProfile(corrupt, "lab.profile");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("acc_unchanged_duration_s"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("lab.profile: line "), std::string::npos) << r.error;

  // Cut inside a key: the partial key is reported, not silently ignored.
  const auto cut = dr::parseProfile(text.substr(0, key + 8) + "\n", "cut.profile");
  EXPECT_FALSE(cut.ok);
  EXPECT_NE(cut.error.find("line "), std::string::npos) << cut.error;
}

TEST(CorruptFiles, TruncatedOrCorruptNoiseTuningNamesTheField) {
  analysis::NoiseTuning t;
  t.sample_rate_hz = 2000;
  t.duration_s = 600;
  const std::string text = analysis::formatNoiseTuning(t);
  ASSERT_TRUE(analysis::parseNoiseTuning(text).ok) << analysis::parseNoiseTuning(text).error;

  const std::size_t last_key = text.rfind("\nacc_");
  ASSERT_NE(last_key, std::string::npos);
  const auto truncated = analysis::parseNoiseTuning(text.substr(0, last_key + 1));
  EXPECT_FALSE(truncated.ok);
  EXPECT_NE(truncated.error.find("missing key 'acc_"), std::string::npos) << truncated.error;

  const auto corrupt =
      analysis::parseNoiseTuning(replaced(text, "sample_rate_hz = 2000", "sample_rate_hz = 2000x"));
  EXPECT_FALSE(corrupt.ok);
  EXPECT_NE(corrupt.error.find("sample_rate_hz"), std::string::npos) << corrupt.error;
  EXPECT_GT(corrupt.error_line, 0);

  const auto nan =
      analysis::parseNoiseTuning(replaced(text, "sample_rate_hz = 2000", "sample_rate_hz = nan"));
  EXPECT_FALSE(nan.ok);
  EXPECT_NE(nan.error.find("sample_rate_hz"), std::string::npos) << nan.error;
}

}  // namespace
