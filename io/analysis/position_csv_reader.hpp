#pragma once
// Reader of a position series from a CSV with a header row: the columns t, px, py and, if
// present, pz (m; any order, other columns ignored). Reads the track that `fuse` writes (rows with
// `dr_active` = 0, before the dead reckoning started, are left out and counted) and a reference
// position file (e.g. motion capture or surveyed points with their times). Plain C++; malformed
// rows are counted and skipped.
#include <cstddef>
#include <string>
#include <vector>

#include "core/analysis/track_error.hpp"

namespace sins::io {

struct PositionCsvRead {
  bool ok = false;
  std::string error;  ///< why the file could not be read (names the path)
  std::vector<analysis::TimedPosition> rows;
  bool has_height = false;        ///< a pz column (else z = 0)
  std::size_t inactive_rows = 0;  ///< dr_active = 0
  /// Rows skipped: missing field, not a number, NaN/Inf position, time not increasing.
  std::size_t bad_rows = 0;
  std::size_t first_bad_line = 0;
};

PositionCsvRead readPositionCsv(const std::string& path);

}  // namespace sins::io
