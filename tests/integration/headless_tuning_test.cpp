// Issue #11 done-when: the tuning file derived by `characterize` from a simulated static capture,
// loaded by `fuse --tuning`, gives attitude errors against the simulator's truth no worse than the
// defaults: static, chair-circle and calibration-tumble, seeds 1-3, both AHRS modes. Also: a bad
// tuning file is refused with its line and exit code 1, and no output is written.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cstdio>

#include "tests/integration/headless_test_support.hpp"

namespace sins::headless::test {
namespace {

/// Tuned may exceed default by at most 2 %: on the simulated ADIS16470 the two agree to 4 digits
/// (the tuning only raises the MEKF noises, which it does not need to, and the seed's own 2 s
/// alignment RMS is above the tuning's floors), while the mappings rejected in
/// core/analysis/ahrs_tuning.hpp (lowering the MEKF noises to the measured ones) were 26-150 %
/// worse on chair-circle, and the seed-to-seed spread of the default itself is ~30 %.
constexpr double kMargin = 0.02;

TEST(HeadlessTuning, DerivedTuningIsNoWorseThanDefaults) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString capture = dir.filePath("static_capture.csv"), noise = dir.filePath("noise.json"),
                tuning = dir.filePath("imu.tuning"), tumble = dir.filePath("cal_tumble.csv"),
                cal = dir.filePath("cal.json");
  // 20 min static at the default 200 Hz (the rate fuse runs at below).
  ASSERT_EQ(runSim({"--scenario", "static", "--seed", "100", "--duration", "1200", "--mag-rate",
                    "10", "--out", capture})
                .exit_code,
            0);
  const RunResult ch =
      runStudio({"characterize", "--input", capture, "--out", noise, "--tuning", tuning});
  ASSERT_EQ(ch.exit_code, 0) << ch.err.toStdString();
  std::printf("%s", ch.out.toStdString().c_str());
  // One magnetometer calibration for every run (the same for default and tuned).
  ASSERT_EQ(runSim({"--scenario", "calibration-tumble", "--seed", "101", "--duration", "120",
                    "--param", "poses=100", "--param", "tumble_stop_s=0.1", "--out", tumble})
                .exit_code,
            0);
  ASSERT_EQ(runStudio({"calibrate", "--input", tumble, "--out", cal}).exit_code, 0);

  const char* scenarios[] = {"static", "chair-circle", "calibration-tumble"};
  const char* modes[] = {"mekf", "seed"};
  for (const char* scenario : scenarios) {
    for (int seed = 1; seed <= 3; ++seed) {
      const QString in = dir.filePath(QStringLiteral("%1_%2.csv").arg(scenario).arg(seed));
      const QString truth = dir.filePath(QStringLiteral("%1_%2_truth.csv").arg(scenario).arg(seed));
      QStringList sim = {"--scenario", scenario, "--seed",  QString::number(seed),
                         "--out",      in,       "--truth", truth};
      if (QLatin1String(scenario) == QLatin1String("static"))
        sim << "--duration"
            << "120";
      ASSERT_EQ(runSim(sim).exit_code, 0) << scenario;
      const Csv truth_csv = readCsv(truth.toStdString());
      for (const char* mode : modes) {
        double rms[2] = {0, 0};
        for (int tuned = 0; tuned < 2; ++tuned) {
          const QString track = dir.filePath("track.csv");
          QStringList args = {"fuse",   "--input", in,      "--calibration", cal,
                              "--mode", mode,      "--out", track,           "-q"};
          if (tuned)
            args << "--tuning" << tuning;
          const RunResult f = runStudio(args);
          ASSERT_TRUE(f.exit_code == 0 || f.exit_code == 2) << f.err.toStdString();
          const TrackErrors e = compareWithTruth(readCsv(track.toStdString()), truth_csv);
          ASSERT_GT(e.compared, 1000u) << scenario << " " << mode;
          rms[tuned] = e.attitude_rms_deg;
        }
        std::printf(
            "[tuning] %-18s seed %d %-4s  attitude RMS default %.4f deg  tuned %.4f deg"
            "  (%+.1f %%)\n",
            scenario, seed, mode, rms[0], rms[1], 100.0 * (rms[1] / rms[0] - 1.0));
        ASSERT_TRUE(std::isfinite(rms[0]) && std::isfinite(rms[1])) << scenario << " " << mode;
        EXPECT_LE(rms[1], rms[0] * (1.0 + kMargin)) << scenario << " seed " << seed << " " << mode;
      }
    }
  }
}

TEST(HeadlessTuning, BadTuningFileIsRefusedWithItsLineAndNoOutput) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString in = dir.filePath("in.csv"), bad = dir.filePath("bad.tuning"),
                track = dir.filePath("track.csv"), summary = dir.filePath("summary.json");
  ASSERT_EQ(runSim({"--scenario", "static", "--duration", "5", "--out", in}).exit_code, 0);
  ASSERT_TRUE(writeText(bad,
                        "format = sins-noise-tuning 1\nsample_rate_hz = 200\n"
                        "gyro_arw_rad_sqrt_s = fast\n"));
  const RunResult f =
      runStudio({"fuse", "--input", in, "--tuning", bad, "--out", track, "--summary", summary});
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_TRUE(f.err.contains("line 3")) << f.err.toStdString();
  EXPECT_TRUE(f.err.contains("gyro_arw_rad_sqrt_s")) << f.err.toStdString();
  EXPECT_FALSE(QFile::exists(track));
  EXPECT_FALSE(QFile::exists(summary));
  const RunResult missing =
      runStudio({"fuse", "--input", in, "--tuning", dir.filePath("none.tuning"), "--out", track});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_TRUE(missing.err.contains("none.tuning")) << missing.err.toStdString();
  EXPECT_FALSE(QFile::exists(track));
}

}  // namespace
}  // namespace sins::headless::test
