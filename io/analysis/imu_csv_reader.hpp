#pragma once
// Reader of the project CSV for the characterisation (t,gx,gy,gz,ax,ay,az,mx,my,mz in SI; the
// magnetometer fields may be empty): IMU samples only, malformed rows counted and skipped.
// Plain C++ (used by `characterize` and the GUI's characterisation view).
#include <cstddef>
#include <string>
#include <vector>

#include "core/types/samples.hpp"

namespace sins::io {

struct ImuCsvRead {
  bool ok = false;
  std::string error;
  std::vector<ImuSample> samples;
  std::size_t bad_rows = 0;  ///< rows skipped: wrong field count or unparsable number
  std::size_t first_bad_line = 0;
};

ImuCsvRead readProjectImuCsv(const std::string& path);

}  // namespace sins::io
