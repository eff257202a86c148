#pragma once
// The cells of one CSV line and their numbers, shared by the analysis readers (orientation and
// position series). Plain C++.
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace sins::io {

/// Splits at commas; each cell trimmed of spaces (and a trailing '\r').
std::vector<std::string_view> splitCsvCells(std::string_view line);

/// Parses a whole cell as a number; "nan" (any case) is NaN. False if it is not a number.
bool parseCsvNumber(std::string_view cell, double* value);

/// Opens `path` and reads its header row into *header_line. False with *error naming the path
/// (cannot open; empty file: "a header row <needed> is needed").
bool openCsvWithHeader(const std::string& path, std::string_view needed, std::ifstream* in,
                       std::string* header_line, std::string* error);

/// Index of the header cell named `name`, or header.size() if there is none.
std::size_t csvColumn(const std::vector<std::string_view>& header, std::string_view name);

}  // namespace sins::io
