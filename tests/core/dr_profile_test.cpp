// Application profiles: the key = value format round-trips, rejects bad files with the line
// number, and the shipped files in resources/profiles/ are the built-in profiles.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/dr/profile.hpp"

namespace sins::dr {
namespace {

// SINS_TEST_DATA_DIR is <repo>/tests/data (which may not exist): strip it lexically.
const std::string kProfilesDir =
    (std::filesystem::path(SINS_TEST_DATA_DIR).parent_path().parent_path() / "resources" /
     "profiles")
        .string() +
    "/";

std::string fileNameOf(const std::string& name) {
  std::string file = name;
  for (char& c : file) {
    if (c == ' ' || c == '-') {
      c = '_';
    }
  }
  return file + ".profile";
}

TEST(DrProfile, BuiltinsRoundTripThroughText) {
  const auto profiles = builtinProfiles();
  ASSERT_EQ(profiles.size(), 4u);
  for (const auto& p : profiles) {
    const auto parsed = parseProfile(formatProfile(p));
    ASSERT_TRUE(parsed.ok) << parsed.error;
    EXPECT_EQ(parsed.profile.name, p.name);
    EXPECT_EQ(parsed.profile.description, p.description);
    EXPECT_TRUE(sameParams(parsed.profile.params, p.params)) << p.name;
    EXPECT_EQ(parsed.profile.params.detector.sigma_gyro_rad_s, p.params.detector.sigma_gyro_rad_s);
  }
  EXPECT_FALSE(sameParams(profiles[0].params, profiles[3].params));
}

TEST(DrProfile, ShippedFilesAreTheBuiltins) {
  for (const auto& p : builtinProfiles()) {
    const std::string path = kProfilesDir + fileNameOf(p.name);
    const auto loaded = loadProfileFile(path);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    EXPECT_EQ(loaded.profile.name, p.name);
    EXPECT_TRUE(sameParams(loaded.profile.params, p.params))
        << path << " differs from the built-in";
  }
}

TEST(DrProfile, FormattedProfileLoadsBackFromAFile) {
  auto p = builtinProfile("carpet").profile;
  p.params.max_acc_m_s2 = 0.75;
  const std::string path =
      (std::filesystem::temp_directory_path() / "sins_dr_profile_test.profile").string();
  std::ofstream(path, std::ios::binary) << formatProfile(p);  // a fixture, not the app's writer
  const auto loaded = loadProfileFile(path);
  std::remove(path.c_str());
  ASSERT_TRUE(loaded.ok) << loaded.error;
  EXPECT_EQ(loaded.profile.params.max_acc_m_s2, 0.75);
  EXPECT_TRUE(sameParams(loaded.profile.params, p.params));
}

TEST(DrProfile, MissingKeysKeepDefaultsAndCommentsAreIgnored) {
  const auto r = parseProfile(
      "# my floor\n\nname = tile  # trailing comment\nacc_unchanged_duration_s = 0.6\r\n"
      "zupt_mode = rules_or_detector\ndetector_type = angular_rate_energy\n"
      "constrain_vertical = false\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.profile.name, "tile");
  EXPECT_EQ(r.profile.params.acc_unchanged_duration_s, 0.6);
  EXPECT_EQ(r.profile.params.zupt_mode, ZuptMode::kRulesOrDetector);
  EXPECT_EQ(r.profile.params.detector.type, DetectorType::kAngularRateEnergy);
  EXPECT_FALSE(r.profile.params.constrain_vertical);
  EXPECT_EQ(r.profile.params.vel_unchanged_duration_s,
            DeadReckoningParams{}.vel_unchanged_duration_s);
}

void expectError(const std::string& text, const std::string& expected) {
  const auto r = parseProfile(text, "floor.profile");
  EXPECT_FALSE(r.ok) << text;
  EXPECT_NE(r.error.find(expected), std::string::npos) << "got: " << r.error;
}

TEST(DrProfile, BadFilesAreRejectedWithTheLineNumber) {
  expectError("name = x\nfoo = 1\n", "floor.profile: line 2: unknown key 'foo'");
  expectError("name = x\n\nmax_acc_m_s2 = fast\n", "line 3: max_acc_m_s2: 'fast' is not a number");
  expectError("name = x\nmax_acc_m_s2 = 1.0x\n", "line 2: max_acc_m_s2: '1.0x' is not a number");
  expectError("name = x\nmax_acc_m_s2 = nan\n", "'nan' is not a number");
  expectError("name = x\nmax_acc_m_s2 = -1\n", "line 2: max_acc_m_s2: -1 is outside");
  expectError("name = x\nbaseline_forgetting_per_s = 1\n", "is outside");
  expectError("name = x\ndetector_window_samples = 2.5\n", "'2.5' is not an integer");
  expectError("name = x\nconstrain_vertical = yes\n", "'yes' is not true or false");
  expectError("name = x\nzupt_mode = always\n",
              "'always' is not one of: off, kinematic_rules, detector, rules_or_detector");
  expectError("name = x\nzupt_mode = off\nzupt_mode = detector\n", "line 3: duplicate key");
  expectError("name = x\njust words\n", "line 2: expected 'key = value'");
  expectError("name = x\n= 3\n", "line 2: missing key");
  expectError("name = x\nmax_step_s =\n", "line 2: missing value for 'max_step_s'");
  expectError("max_step_s = 0.1\n", "no 'name = ...' line");
  EXPECT_NE(loadProfileFile("/nonexistent/x.profile").error.find("cannot open"), std::string::npos);
}

TEST(DrProfile, UnknownBuiltinListsTheKnownOnes) {
  const auto r = builtinProfile("ice rink");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("'lab floor', 'carpet', 'cart', 'foot-mounted'"), std::string::npos)
      << r.error;
  EXPECT_TRUE(builtinProfile("foot-mounted").ok);
}

}  // namespace
}  // namespace sins::dr
