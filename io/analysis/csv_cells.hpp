#pragma once
// The cells of one CSV line and their numbers, shared by the analysis readers (orientation and
// position series). Plain C++.
#include <string_view>
#include <vector>

namespace sins::io {

/// Splits at commas; each cell trimmed of spaces (and a trailing '\r').
std::vector<std::string_view> splitCsvCells(std::string_view line);

/// Parses a whole cell as a number; "nan" (any case) is NaN. False if it is not a number.
bool parseCsvNumber(std::string_view cell, double* value);

/// Index of the header cell named `name`, or header.size() if there is none.
std::size_t csvColumn(const std::vector<std::string_view>& header, std::string_view name);

}  // namespace sins::io
