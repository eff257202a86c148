// The position-series reader on small files with known contents: the fuse track's columns,
// a reference without height, rows before the DR started, malformed rows, and missing columns.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <fstream>
#include <string>

#include "io/analysis/position_csv_reader.hpp"

namespace sins::io {
namespace {

class PositionCsvReader : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_.filePath(QString::fromStdString(name)).toStdString();
    std::ofstream(path) << text;
    return path;
  }
  QTemporaryDir dir_;
};

TEST_F(PositionCsvReader, ReadsTheTrackColumnsAndSkipsRowsBeforeTheDrStarted) {
  const std::string path = write("track.csv",
                                 "t,qw,px,py,pz,dr_active\n"
                                 "0.0,1,0,0,0,0\n"
                                 "0.1,1,0,0,0,0\n"
                                 "0.2,1,1.5,-2.0,0.25,1\n"
                                 "0.3,1,1.6,-2.1,0.5,1\n");
  const PositionCsvRead r = readPositionCsv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.has_height);
  EXPECT_EQ(r.inactive_rows, 2u);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(r.rows[0].t_s, 0.2);
  EXPECT_EQ(r.rows[0].pos_m, Eigen::Vector3d(1.5, -2.0, 0.25));
  EXPECT_EQ(r.rows[1].pos_m, Eigen::Vector3d(1.6, -2.1, 0.5));
}

TEST_F(PositionCsvReader, ReferenceWithoutHeightAndMalformedRows) {
  const std::string path = write("ref.csv",
                                 "py, t ,px\n"
                                 "2,0,1\n"
                                 "x,1,1\n"    // not a number
                                 "3,0,1\n"    // time repeats
                                 "nan,2,1\n"  // no position
                                 "4,3\n"      // missing cell
                                 "5,4,6\n");
  const PositionCsvRead r = readPositionCsv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.has_height);
  EXPECT_EQ(r.bad_rows, 4u);
  EXPECT_EQ(r.first_bad_line, 3u);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0].pos_m, Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(r.rows[1].pos_m, Eigen::Vector3d(6, 5, 0));
  EXPECT_DOUBLE_EQ(r.rows[1].t_s, 4.0);
}

TEST_F(PositionCsvReader, ClearErrors) {
  EXPECT_NE(readPositionCsv(dir_.filePath("none.csv").toStdString()).error.find("cannot open"),
            std::string::npos);
  const PositionCsvRead no_py = readPositionCsv(write("a.csv", "t,px,pz\n0,1,2\n"));
  EXPECT_FALSE(no_py.ok);
  EXPECT_NE(no_py.error.find("'py'"), std::string::npos) << no_py.error;
  const PositionCsvRead inactive = readPositionCsv(write("b.csv", "t,px,py,dr_active\n0,1,2,0\n"));
  EXPECT_FALSE(inactive.ok);
  EXPECT_NE(inactive.error.find("dr_active"), std::string::npos) << inactive.error;
}

}  // namespace
}  // namespace sins::io
