// `calibrate` end to end on the real HMC5883L sphere (../shared/data) with the bad rows
// inserted into a copy of the file: accepted with the clean file's result, and every file it
// writes is accepted by `fuse --calibration` (applyCalibrationFile).
#include <gtest/gtest.h>

#include <QFile>
#include <QStringList>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/headless/fuse_options.hpp"
#include "app/headless/headless.hpp"
#include "core/calib/motioncal_packet.hpp"
#include "core/pipeline/fusion_pipeline.hpp"
#include "io/calib/mag_calibration_file.hpp"

namespace sins::headless {
namespace {

namespace fs = std::filesystem;

const std::string kHmc = std::string(SINS_SHARED_DATA_DIR) + "/hmc5883l_full_sphere.csv";

class CalibrateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::ifstream(kHmc)) {
      GTEST_SKIP() << "not found: " << kHmc;
    }
    dir_ = fs::temp_directory_path() /
           ("sins_calibrate_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) {
      fs::remove_all(dir_);
    }
  }
  QString path(const std::string& name) const {
    return QString::fromStdString((dir_ / name).string());
  }
  // The HMC5883L file with `row` inserted in time order (before the first later sample).
  QString withRow(const std::string& name, const std::string& row) const {
    std::ifstream in(kHmc);
    std::ofstream out((dir_ / name).string());
    std::string line;
    bool inserted = row.empty();
    std::getline(in, line);
    out << line << "\n";
    const double t_row = row.empty() ? 0.0 : std::stod(row);
    while (std::getline(in, line)) {
      if (!inserted && std::stod(line) > t_row) {
        out << row << "\n";
        inserted = true;
      }
      out << line << "\n";
    }
    return path(name);
  }
  io::MagCalibrationRecord calibrate(const QString& input, const std::string& tag,
                                     QStringList extra = {}) {
    const QString json = path(tag + ".json");
    QStringList args{"calibrate", "--input", input, "--out", json, "--device", "HMC5883L"};
    args += extra;
    EXPECT_EQ(run(args), 0) << tag;  // 0 = accepted
    const io::MagCalibrationFileResult r = io::readMagCalibrationFile(json);
    EXPECT_TRUE(r.ok) << r.error;
    return r.record;
  }
  fs::path dir_;
};

TEST_F(CalibrateCommand, BadRowsAreRejectedAndTheResultIsTheCleanOne) {
  const io::MagCalibrationRecord clean = calibrate(withRow("clean.csv", ""), "clean");
  EXPECT_EQ(clean.device, "HMC5883L");
  EXPECT_FALSE(clean.rm3100_cycle_count.has_value());
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"spike", "53.4,1000,0,0"},
      {"1e30", "53.4,1e30,1e30,1e30"},
      {"1e300", "53.4,1e300,1e300,1e300"},
      {"nan", "53.4,nan,nan,nan"}};
  for (const auto& [tag, row] : variants) {
    const io::MagCalibrationRecord r = calibrate(withRow(tag + ".csv", row), tag);
    EXPECT_TRUE(r.accepted) << tag;
    EXPECT_LT((r.calibration.hard_iron_uT - clean.calibration.hard_iron_uT).cwiseAbs().maxCoeff(),
              0.05)
        << tag;
    EXPECT_LT(std::abs(r.metrics.variance_percent - clean.metrics.variance_percent), 0.01) << tag;
    // The bad row was either screened out by the fit (counted) or refused by the CSV reader.
    EXPECT_LE(r.metrics.far_count + r.metrics.nonfinite_count, 1u) << tag;
    EXPECT_EQ(r.metrics.inlier_count, clean.metrics.inlier_count) << tag;
  }
}

TEST_F(CalibrateCommand, EveryWrittenFormatLoadsIntoFuse) {
  const QString input = withRow("spike.csv", "53.4,1000,0,0");
  const io::MagCalibrationRecord rec =
      calibrate(input, "all",
                {"--c-header", path("all.h"), "--ini", path("all.ini"), "--motioncal",
                 path("all.bin"), "--cycle-count", "200", "--axis-map", "+y,-x,+z"});
  EXPECT_EQ(rec.rm3100_cycle_count, std::optional<std::uint16_t>(200));
  for (const char* ext : {"json", "h", "ini"}) {
    pipeline::PipelineParams params;
    bool accepted = false;
    std::string error;
    ASSERT_TRUE(applyCalibrationFile(path(std::string("all.") + ext), &params, &accepted, &error))
        << ext << ": " << error;
    EXPECT_TRUE(accepted) << ext;
    ASSERT_TRUE(params.mag_calibration.has_value());
    const Eigen::Vector3d m(10, -20, 30);
    EXPECT_LT((params.mag_calibration->apply(m) - rec.calibration.apply(m)).norm(), 1e-4) << ext;
  }
  std::ifstream bin((dir_ / "all.bin").string(), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(bin)),
                                        std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), calib::kMotionCalPacketSize);
  const auto packet = calib::parseMotionCalPacket(bytes);
  ASSERT_TRUE(packet.has_value());
  EXPECT_EQ(packet->hard_iron_uT.cast<float>(), rec.calibration.hard_iron_uT.cast<float>());
  EXPECT_EQ(packet->soft_iron_W.cast<float>(), rec.calibration.soft_iron_W.cast<float>());
}

}  // namespace
}  // namespace sins::headless
