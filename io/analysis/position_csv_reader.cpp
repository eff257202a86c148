#include "io/analysis/position_csv_reader.hpp"

#include <cmath>
#include <fstream>

#include "io/analysis/csv_cells.hpp"

namespace sins::io {

PositionCsvRead readPositionCsv(const std::string& path) {
  PositionCsvRead r;
  std::ifstream in;
  std::string line;
  if (!openCsvWithHeader(path, "t,px,py[,pz]", &in, &line, &r.error))
    return r;
  const auto header = splitCsvCells(line);
  const std::size_t n = header.size();
  const std::size_t col_t = csvColumn(header, "t");
  const std::size_t col_x = csvColumn(header, "px");
  const std::size_t col_y = csvColumn(header, "py");
  const std::size_t col_z = csvColumn(header, "pz");
  const std::size_t col_active = csvColumn(header, "dr_active");
  if (col_t == n || col_x == n || col_y == n) {
    r.error = path + ": no column '" + std::string(col_t == n ? "t" : (col_x == n ? "px" : "py")) +
              "' in the header (t,px,py[,pz] needed)";
    return r;
  }
  r.has_height = col_z < n;

  std::size_t line_no = 1;
  const auto bad = [&] {
    if (r.bad_rows++ == 0)
      r.first_bad_line = line_no;
  };
  const auto number = [](const std::vector<std::string_view>& cells, std::size_t col, double* v) {
    return col < cells.size() && parseCsvNumber(cells[col], v);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r")
      continue;
    const auto cells = splitCsvCells(line);
    double active = 1.0;
    if (col_active < n && number(cells, col_active, &active) && active == 0.0) {
      ++r.inactive_rows;
      continue;
    }
    analysis::TimedPosition p;
    double z = 0.0;
    const bool parsed = number(cells, col_t, &p.t_s) && number(cells, col_x, &p.pos_m.x()) &&
                        number(cells, col_y, &p.pos_m.y()) &&
                        (!r.has_height || number(cells, col_z, &z));
    p.pos_m.z() = z;
    if (!parsed || !std::isfinite(p.t_s) || !p.pos_m.allFinite() ||
        (!r.rows.empty() && p.t_s <= r.rows.back().t_s)) {
      bad();
      continue;
    }
    r.rows.push_back(p);
  }
  if (r.rows.empty()) {
    r.error =
        path + ": no readable rows" + (r.inactive_rows > 0 ? " (every row has dr_active = 0)" : "");
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace sins::io
