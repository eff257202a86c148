// The orientation-series reader on small files with known contents: columns in any order, the
// BROAD truth's nan rows and movement flag, malformed rows counted, missing columns named.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <cmath>
#include <fstream>
#include <string>

#include "io/analysis/orientation_csv_reader.hpp"

namespace sins::io {
namespace {

class OrientationCsvReader : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_.filePath(QString::fromStdString(name)).toStdString();
    std::ofstream(path) << text;
    return path;
  }
  QTemporaryDir dir_;
};

TEST_F(OrientationCsvReader, ReadsTruthWithNanAndMovementInAnyColumnOrder) {
  const std::string path = write("truth.csv",
                                 "movement,qz,qy,qx,qw,t\n"
                                 "0,nan,nan,nan,nan,0.0\n"
                                 "1,0,0,0,2,0.1\n"       // not a unit quaternion: a bad row
                                 "1,0,0,0,1.005,0.15\n"  // unit within round-off: normalised
                                 "1,0.7071068,0,0,0.7071068,0.2\n");
  const OrientationCsvRead r = readOrientationCsv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.has_movement);
  EXPECT_EQ(r.bad_rows, 1u);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_FALSE(r.rows[0].finite);
  EXPECT_FALSE(r.rows[0].moving);
  EXPECT_TRUE(r.rows[1].finite);
  EXPECT_DOUBLE_EQ(r.rows[1].q_nav_body.w(), 1.0);
  EXPECT_TRUE(r.rows[2].moving);
  EXPECT_NEAR(r.rows[2].q_nav_body.z(), std::sqrt(0.5), 1e-7);
}

TEST_F(OrientationCsvReader, CountsMalformedRowsAndNamesTheFirst) {
  const std::string path = write("track.csv",
                                 "t,qw,qx,qy,qz,roll\n"
                                 "0.0,1,0,0,0,0\n"
                                 "0.1,1,0,zero,0,0\n"  // not a number
                                 "0.0,1,0,0,0,0\n"     // time not increasing
                                 "0.2,1,0\n"           // missing fields
                                 "0.3,1,0,0,0,0\n");
  const OrientationCsvRead r = readOrientationCsv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.has_movement);
  EXPECT_EQ(r.bad_rows, 3u);
  EXPECT_EQ(r.first_bad_line, 3u);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_TRUE(r.rows[1].moving);  // no movement column: every row counts as moving
}

TEST_F(OrientationCsvReader, MissingColumnOrFileIsAClearError) {
  const OrientationCsvRead no_qz = readOrientationCsv(write("a.csv", "t,qw,qx,qy\n0,1,0,0\n"));
  EXPECT_FALSE(no_qz.ok);
  EXPECT_NE(no_qz.error.find("'qz'"), std::string::npos) << no_qz.error;
  const OrientationCsvRead missing = readOrientationCsv(dir_.filePath("none.csv").toStdString());
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("none.csv"), std::string::npos) << missing.error;
  const OrientationCsvRead empty = readOrientationCsv(write("e.csv", "t,qw,qx,qy,qz\n"));
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.error.find("no readable rows"), std::string::npos) << empty.error;
}

}  // namespace
}  // namespace sins::io
