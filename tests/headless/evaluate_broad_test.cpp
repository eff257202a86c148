// The real-sensor AHRS issue's bar on the 12 BROAD recordings (../shared/data/broad, optical
// truth; skips without them): `fuse --mode mekf|seed --frame enu` then `evaluate`, the published
// metric (RMSE over the moving samples, mean over the trials), and on every recording ZUPT and
// the accelerometer suspension on the samples the truth marks as still.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/headless/headless.hpp"
#include "io/analysis/csv_cells.hpp"
#include "io/analysis/orientation_csv_reader.hpp"

namespace sins::headless {
namespace {

namespace fs = std::filesystem;

const fs::path kBroad = fs::path(SINS_SHARED_DATA_DIR) / "broad";

std::vector<std::string> trials() {
  std::vector<std::string> names;
  if (!fs::is_directory(kBroad))
    return names;
  for (const auto& e : fs::directory_iterator(kBroad)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 4 && f.ends_with(".csv") && !f.ends_with(".truth.csv"))
      names.push_back(f.substr(0, f.size() - 4));
  }
  std::sort(names.begin(), names.end());
  return names;
}

QJsonObject readJson(const fs::path& p) {
  QFile f(QString::fromStdString(p.string()));
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return QJsonDocument::fromJson(f.readAll()).object();
}

struct TrialResult {
  double total_deg = 0, heading_deg = 0, inclination_deg = 0;
  std::size_t still = 0, zupt_at_still = 0, suspended_at_still = 0;
};

class EvaluateBroad : public ::testing::Test {
 protected:
  void SetUp() override {
    names_ = trials();
    if (names_.size() != 12)
      GTEST_SKIP() << "the 12 BROAD recordings are not in " << kBroad;
    // A fresh folder per run: tests of this file run in parallel, and other runs may too.
    ASSERT_TRUE(tmp_.isValid());
    dir_ = fs::path(tmp_.path().toStdString());
  }

  /// fuse + evaluate one trial; the still-sample statistics from the track's zupt column and
  /// the acc_gate code of a suspension (11).
  TrialResult runTrial(const std::string& name, const char* mode) {
    const fs::path input = kBroad / (name + ".csv");
    const fs::path truth = kBroad / (name + ".truth.csv");
    const fs::path track = dir_ / (name + "." + mode + ".track.csv");
    const fs::path eval = dir_ / (name + "." + mode + ".eval.json");
    EXPECT_EQ(run({"fuse", "--mode", mode, "--frame", "enu", "--input",
                   QString::fromStdString(input.string()), "--out",
                   QString::fromStdString(track.string())}),
              kExitOk)
        << name;
    EXPECT_EQ(run({"evaluate", "--track", QString::fromStdString(track.string()), "--truth",
                   QString::fromStdString(truth.string()), "--summary",
                   QString::fromStdString(eval.string())}),
              kExitOk)
        << name;
    TrialResult r;
    const QJsonObject moving = readJson(eval)["moving"].toObject();
    r.total_deg = moving["total_deg"].toDouble(NAN);
    r.heading_deg = moving["heading_deg"].toDouble(NAN);
    r.inclination_deg = moving["inclination_deg"].toDouble(NAN);
    countStill(track, truth, &r);
    return r;
  }

  static void countStill(const fs::path& track, const fs::path& truth, TrialResult* r) {
    const io::OrientationCsvRead ref = io::readOrientationCsv(truth.string());
    std::ifstream in(track);
    std::string line;
    std::getline(in, line);
    const std::string header_line = line;
    const auto header = io::splitCsvCells(header_line);
    const std::size_t zupt_col = io::csvColumn(header, "zupt");
    const std::size_t acc_gate_col = io::csvColumn(header, "acc_gate");
    ASSERT_LT(zupt_col, header.size());
    ASSERT_LT(acc_gate_col, header.size());
    std::size_t k = 0;
    while (std::getline(in, line) && k < ref.rows.size()) {
      const bool still = !ref.rows[k++].moving;
      if (!still)
        continue;
      const auto cells = io::splitCsvCells(line);
      ASSERT_LT(std::max(zupt_col, acc_gate_col), cells.size()) << line;
      ++r->still;
      r->zupt_at_still += cells[zupt_col] == "1";
      r->suspended_at_still += cells[acc_gate_col] == "11";  // suspended (docs/headless.md)
    }
  }

  std::vector<std::string> names_;
  QTemporaryDir tmp_;
  fs::path dir_;
};

TEST_F(EvaluateBroad, MekfBeatsTheBestPublishedFilterOnAverage) {
  double total = 0, heading = 0, inclination = 0, worst = 0;
  for (const auto& name : names_) {
    const TrialResult r = runTrial(name, "mekf");
    const double zupt_pct = 100.0 * r.zupt_at_still / std::max<std::size_t>(1, r.still);
    std::printf(
        "[broad] mekf %-46s total %5.2f heading %5.2f inclination %5.2f deg | ZUPT on "
        "%5.1f %% of %zu still samples, suspended on %zu\n",
        name.c_str(), r.total_deg, r.heading_deg, r.inclination_deg, zupt_pct, r.still,
        r.suspended_at_still);
    total += r.total_deg;
    heading += r.heading_deg;
    inclination += r.inclination_deg;
    worst = std::max(worst, r.total_deg);
    // ZUPT on (nearly) every still sample; the accelerometer never suspended on one.
    EXPECT_GE(zupt_pct, 95.0) << name;
    EXPECT_EQ(r.suspended_at_still, 0u) << name;
  }
  const double n = static_cast<double>(names_.size());
  std::printf("[broad] mekf mean total %.3f heading %.3f inclination %.3f deg, worst %.2f deg\n",
              total / n, heading / n, inclination / n, worst);
  // VQF 2.1.1 with its defaults on the same trials: 2.17 / 2.01 / 0.65 deg.
  EXPECT_LT(total / n, 2.17);
  EXPECT_LT(heading / n, 2.01);
  EXPECT_LT(inclination / n, 0.66);
}

TEST_F(EvaluateBroad, SeedKeepsTheArticlesStructureAndWorks) {
  double total = 0, worst = 0;
  for (const auto& name : names_) {
    const TrialResult r = runTrial(name, "seed");
    std::printf("[broad] seed %-46s total %5.2f heading %5.2f inclination %5.2f deg\n",
                name.c_str(), r.total_deg, r.heading_deg, r.inclination_deg);
    total += r.total_deg;
    worst = std::max(worst, r.total_deg);
  }
  const double n = static_cast<double>(names_.size());
  std::printf("[broad] seed mean total %.3f deg, worst %.2f deg\n", total / n, worst);
  EXPECT_LT(total / n, 6.0);
}

}  // namespace
}  // namespace sins::headless
