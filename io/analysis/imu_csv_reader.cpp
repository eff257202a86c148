#include "io/analysis/imu_csv_reader.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <limits>
#include <string_view>

namespace sins::io {
namespace {

constexpr std::array<const char*, 10> kColumns = {"t",  "gx", "gy", "gz", "ax",
                                                  "ay", "az", "mx", "my", "mz"};

// Parses one field; empty means "absent" (allowed only for the magnetometer columns).
bool parseField(std::string_view field, double& value) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t'))
    field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r'))
    field.remove_suffix(1);
  if (field.empty())
    return false;
  if (field.front() == '+')
    field.remove_prefix(1);
  const auto r = std::from_chars(field.data(), field.data() + field.size(), value);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

}  // namespace

ImuCsvRead readProjectImuCsv(const std::string& path) {
  ImuCsvRead read;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    read.error = "cannot open '" + path + "'";
    return read;
  }
  std::string line;
  if (!std::getline(in, line)) {
    read.error = "'" + path + "' is empty";
    return read;
  }
  std::string header;
  for (char ch : line) {
    if (ch != ' ' && ch != '\r' && ch != '\t')
      header += ch;
  }
  std::string expected;
  for (const char* c : kColumns)
    expected += (expected.empty() ? "" : ",") + std::string(c);
  if (header != expected) {
    read.error = "line 1: expected the header '" + expected + "'";
    return read;
  }
  std::size_t line_number = 1;
  std::vector<std::string_view> fields;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r")
      continue;
    fields.clear();
    std::size_t start = 0;
    for (;;) {
      const auto comma = line.find(',', start);
      fields.emplace_back(line.data() + start,
                          (comma == std::string::npos ? line.size() : comma) - start);
      if (comma == std::string::npos)
        break;
      start = comma + 1;
    }
    std::array<double, 7> v{};
    bool good = fields.size() == kColumns.size();
    for (std::size_t i = 0; good && i < v.size(); ++i)
      good = parseField(fields[i], v[i]);
    if (!good) {
      if (read.bad_rows++ == 0)
        read.first_bad_line = line_number;
      continue;
    }
    ImuSample s;
    s.t_s = v[0];
    s.gyro_body_rad_s = {v[1], v[2], v[3]};
    s.acc_body_m_s2 = {v[4], v[5], v[6]};
    s.temperature_c = std::numeric_limits<double>::quiet_NaN();  // not in the project CSV
    read.samples.push_back(s);
  }
  read.ok = true;
  return read;
}

}  // namespace sins::io
