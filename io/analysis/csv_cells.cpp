#include "io/analysis/csv_cells.hpp"

#include <cstdlib>
#include <string>

namespace sins::io {

std::vector<std::string_view> splitCsvCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view cell =
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' '))
      cell.remove_suffix(1);
    while (!cell.empty() && cell.front() == ' ')
      cell.remove_prefix(1);
    cells.push_back(cell);
    if (comma == std::string_view::npos)
      return cells;
    start = comma + 1;
  }
}

bool parseCsvNumber(std::string_view cell, double* value) {
  if (cell.empty())
    return false;
  const std::string text(cell);
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

bool openCsvWithHeader(const std::string& path, std::string_view needed, std::ifstream* in,
                       std::string* header_line, std::string* error) {
  in->open(path);
  if (!*in) {
    *error = "cannot open " + path;
    return false;
  }
  if (!std::getline(*in, *header_line)) {
    *error = path + ": empty file (a header row " + std::string(needed) + " is needed)";
    return false;
  }
  return true;
}

std::size_t csvColumn(const std::vector<std::string_view>& header, std::string_view name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name)
      return i;
  return header.size();
}

}  // namespace sins::io
