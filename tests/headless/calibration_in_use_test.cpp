// Fault: a corrupt or truncated calibration file is loaded while a good calibration is in use.
// Expected: the load fails with an error that names the field (for a truncated file: the byte
// where it broke off and the field there), and the calibration in use is exactly the previous
// one. The holder of the calibration in use on the headless path is the pipeline's settings
// (PipelineParams::mag_calibration, which fuse and monitor hand to their FusionPipeline).
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <string>

#include <gtest/gtest.h>

#include "app/headless/fuse_options.hpp"
#include "core/pipeline/fusion_pipeline.hpp"
#include "io/calib/mag_calibration_file.hpp"

namespace {

using namespace sins;

calib::MagCalibration inUseCalibration() {
  calib::MagCalibration c;
  c.hard_iron_uT = {12.5, -3.25, 40.0};
  c.soft_iron_W << 1.02, 0.01, -0.005, 0.01, 0.98, 0.002, -0.005, 0.002, 1.0;
  c.field_uT = 48.7;
  return c;
}

calib::MagCalibration newCalibration() {
  calib::MagCalibration c;
  c.hard_iron_uT = {-7.0, 21.0, 3.5};
  c.soft_iron_W << 0.95, 0.0, 0.0, 0.0, 1.05, 0.0, 0.0, 0.0, 1.0;
  c.field_uT = 51.2;
  return c;
}

std::string newCalibrationJson() {
  io::MagCalibrationRecord rec;
  rec.calibration = newCalibration();
  rec.accepted = true;
  rec.created_utc = "2026-12-13T06:00:00Z";
  rec.app_version = "0.1.0";
  return io::magCalibrationToJson(rec);
}

/// The new calibration's JSON with one field replaced.
std::string withField(const char* key, const QJsonValue& value) {
  QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(newCalibrationJson())).object();
  o[QLatin1String(key)] = value;
  return QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
}

void expectSame(const calib::MagCalibration& a, const calib::MagCalibration& b) {
  EXPECT_EQ(a.hard_iron_uT, b.hard_iron_uT);
  EXPECT_EQ(a.soft_iron_W, b.soft_iron_W);
  EXPECT_EQ(a.field_uT, b.field_uT);
}

class CalibrationInUse : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    params_.mag_calibration = inUseCalibration();
  }
  QString write(const std::string& text) {
    const QString path = dir_.filePath(QStringLiteral("calibration_%1.json").arg(++files_));
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text.data(), static_cast<qint64>(text.size()));
    return path;
  }
  /// Loads `text` as the new calibration; returns the error (empty on success).
  std::string load(const std::string& text) {
    bool accepted = false;
    std::string error;
    const bool ok = headless::applyCalibrationFile(write(text), &params_, &accepted, &error);
    EXPECT_EQ(ok, error.empty()) << error;
    return error;
  }
  /// The calibration in use is still the previous one, also in a pipeline built from it.
  void expectPreviousInUse() {
    ASSERT_TRUE(params_.mag_calibration.has_value());
    expectSame(*params_.mag_calibration, inUseCalibration());
    const pipeline::FusionPipeline fusion(params_);
    ASSERT_TRUE(fusion.params().mag_calibration.has_value());
    expectSame(*fusion.params().mag_calibration, inUseCalibration());
  }

  QTemporaryDir dir_;
  int files_ = 0;
  pipeline::PipelineParams params_;
};

TEST_F(CalibrationInUse, AGoodFileReplacesTheCalibrationInUse) {
  EXPECT_EQ(load(newCalibrationJson()), "");
  ASSERT_TRUE(params_.mag_calibration.has_value());
  expectSame(*params_.mag_calibration, newCalibration());
}

TEST_F(CalibrationInUse, CorruptFileNamesTheFieldAndKeepsThePreviousCalibration) {
  struct Case {
    const char* key;
    QJsonValue value;
  };
  const Case cases[] = {
      {"hard_iron_uT", QJsonArray{1.0, 2.0}},
      {"hard_iron_uT", QJsonArray{1.0, QStringLiteral("x"), 3.0}},
      {"soft_iron_W", QJsonArray{QJsonArray{1.0, 0.0, 0.0}, QJsonArray{0.0, 1.0, 0.0}}},
      {"soft_iron_W", QJsonArray{QJsonArray{-1.0, 0.0, 0.0}, QJsonArray{0.0, 1.0, 0.0},
                                 QJsonArray{0.0, 0.0, 1.0}}},  // not positive definite
      {"field_uT", QStringLiteral("fifty")},
      {"fit_model", QStringLiteral("banana")},
  };
  for (const Case& c : cases) {
    const std::string error = load(withField(c.key, c.value));
    EXPECT_NE(error.find(c.key), std::string::npos) << c.key << ": " << error;
    expectPreviousInUse();
  }
}

TEST_F(CalibrationInUse, TruncatedFileSaysWhereItBrokeOffAndKeepsThePreviousCalibration) {
  const std::string json = newCalibrationJson();
  // Cut inside the soft-iron matrix: the error gives the byte and the field it was in.
  const std::size_t in_w = json.find("\"soft_iron_W\"") + 30;
  ASSERT_LT(in_w, json.size());
  const std::string error = load(json.substr(0, in_w));
  EXPECT_NE(error.find("at byte"), std::string::npos) << error;
  EXPECT_NE(error.find("in or after field 'soft_iron_W'"), std::string::npos) << error;
  expectPreviousInUse();

  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, json.size() / 3, json.size() - 2}) {
    EXPECT_NE(load(json.substr(0, cut)), "") << "cut at " << cut;
    expectPreviousInUse();
  }
}

TEST_F(CalibrationInUse, MissingFileKeepsThePreviousCalibration) {
  bool accepted = false;
  std::string error;
  EXPECT_FALSE(headless::applyCalibrationFile(dir_.filePath(QStringLiteral("absent.json")),
                                              &params_, &accepted, &error));
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
  expectPreviousInUse();
}

}  // namespace
