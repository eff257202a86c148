#pragma once
// Reader of an orientation series from a CSV with a header row: the columns t, qw, qx, qy, qz
// (any order, other columns ignored) and, if present, `movement` (0/1). Reads both the track
// that `fuse` writes and a reference (`NAME.truth.csv` of the BROAD recordings: sensor -> ENU,
// `nan` where the markers were not seen). Plain C++; malformed rows are counted and skipped.
#include <cstddef>
#include <string>
#include <vector>

#include "core/math/rotation.hpp"

namespace sins::io {

struct OrientationRow {
  double t_s = 0.0;
  Quat q_nav_body = Quat::Identity();  ///< normalised; not valid if !finite
  bool finite = true;                  ///< false where the file has nan (no reference)
  bool moving = true;                  ///< the `movement` column; true if there is none
};

struct OrientationCsvRead {
  bool ok = false;
  std::string error;  ///< why the file could not be read (names the path)
  std::vector<OrientationRow> rows;
  bool has_movement = false;
  std::size_t bad_rows = 0;  ///< rows skipped: missing field, not a number, time not increasing,
                             ///< |q| not 1 within 1 %
  std::size_t first_bad_line = 0;
};

OrientationCsvRead readOrientationCsv(const std::string& path);

}  // namespace sins::io
