#include "io/analysis/orientation_csv_reader.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <string_view>

#include "io/analysis/csv_cells.hpp"

namespace sins::io {

OrientationCsvRead readOrientationCsv(const std::string& path) {
  OrientationCsvRead r;
  std::ifstream in;
  std::string line;
  if (!openCsvWithHeader(path, "t,qw,qx,qy,qz", &in, &line, &r.error))
    return r;
  const auto header = splitCsvCells(line);
  constexpr std::array<std::string_view, 5> kNames{"t", "qw", "qx", "qy", "qz"};
  std::array<std::size_t, 5> col{};
  for (std::size_t k = 0; k < kNames.size(); ++k) {
    col[k] = csvColumn(header, kNames[k]);
    if (col[k] == header.size()) {
      r.error = path + ": no column '" + std::string(kNames[k]) +
                "' in the header (t,qw,qx,qy,qz needed)";
      return r;
    }
  }
  const std::size_t movement_col = csvColumn(header, "movement");
  r.has_movement = movement_col < header.size();

  std::size_t line_no = 1;
  auto bad = [&] {
    if (r.bad_rows++ == 0)
      r.first_bad_line = line_no;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r")
      continue;
    const auto cells = splitCsvCells(line);
    std::array<double, 5> v{};
    bool parsed = true;
    for (std::size_t k = 0; k < col.size() && parsed; ++k)
      parsed = col[k] < cells.size() && parseCsvNumber(cells[col[k]], &v[k]);
    double movement = 1.0;
    if (parsed && r.has_movement)
      parsed = movement_col < cells.size() && parseCsvNumber(cells[movement_col], &movement);
    if (!parsed || !std::isfinite(v[0]) || (!r.rows.empty() && v[0] <= r.rows.back().t_s)) {
      bad();
      continue;
    }
    OrientationRow row;
    row.t_s = v[0];
    const Quat q(v[1], v[2], v[3], v[4]);
    row.finite = q.coeffs().allFinite();
    if (row.finite) {
      // A unit quaternion written with a few digits; anything else is not an orientation.
      if (std::abs(q.norm() - 1.0) > 0.01) {
        bad();
        continue;
      }
      row.q_nav_body = q.normalized();
    }
    row.moving = movement != 0.0;
    r.rows.push_back(row);
  }
  if (r.rows.empty()) {
    r.error = path + ": no readable rows";
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace sins::io
