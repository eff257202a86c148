#include "io/wire/csv_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace sins::wire {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '"'))
    s.remove_suffix(1);
  return s;
}

// Lower case, '_' and '-' as spaces, single spaces; µ (UTF-8 C2 B5 or micro sign) as 'u'.
std::string normalise(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xB5) {
      out.push_back('u');
      ++i;
      continue;
    }
    if (c == 0xCE && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xBC) {
      out.push_back('u');  // Greek mu
      ++i;
      continue;
    }
    if (c == '_' || c == '-')
      c = ' ';
    if (c == ' ' && (out.empty() || out.back() == ' '))
      continue;
    out.push_back(static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c));
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}

// "Gyroscope X (deg/s)" -> name "gyroscope x", unit "deg/s". Units in () or [].
void splitUnit(const std::string& field, std::string& name, std::string& unit) {
  const auto open = field.find_first_of("([");
  if (open == std::string::npos) {
    name = field;
    unit.clear();
    return;
  }
  const auto close = field.find_first_of(")]", open);
  unit = field.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1);
  name = field.substr(0, open);
  while (!name.empty() && name.back() == ' ')
    name.pop_back();
  while (!unit.empty() && unit.front() == ' ')
    unit.erase(unit.begin());
  while (!unit.empty() && unit.back() == ' ')
    unit.pop_back();
}

enum class Quantity { None, Time, Gyro, Accel, Mag, Temp };

struct Column {
  Quantity q = Quantity::None;
  int axis = -1;
  bool long_name = false;  // "gyroscope x" rather than "gx"
};

Column classify(const std::string& name) {
  if (name == "t" || name == "time" || name == "timestamp")
    return {Quantity::Time, -1, false};
  if (name == "temp" || name == "temperature")
    return {Quantity::Temp, -1, false};
  if (name.empty())
    return {};
  const char last = name.back();
  if (last < 'x' || last > 'z')
    return {};
  const int axis = last - 'x';
  std::string stem = name.substr(0, name.size() - 1);
  if (!stem.empty() && stem.back() == ' ')
    stem.pop_back();
  struct Stem {
    const char* text;
    Quantity q;
    bool long_name;
  };
  static const Stem kStems[] = {
      {"g", Quantity::Gyro, false},          {"gyr", Quantity::Gyro, false},
      {"gyro", Quantity::Gyro, false},       {"gyroscope", Quantity::Gyro, true},
      {"a", Quantity::Accel, false},         {"acc", Quantity::Accel, false},
      {"accel", Quantity::Accel, false},     {"accelerometer", Quantity::Accel, true},
      {"m", Quantity::Mag, false},           {"mag", Quantity::Mag, false},
      {"magnetometer", Quantity::Mag, true},
  };
  for (const Stem& s : kStems)
    if (stem == s.text)
      return {s.q, axis, s.long_name};
  return {};
}

struct UnitMatch {
  bool known = false;
  double factor = 1.0;
  int code = 0;  // enum value of the unit
};

UnitMatch timeUnit(const std::string& u) {
  if (u.empty() || u == "s" || u == "sec")
    return {true, 1.0, static_cast<int>(TimeUnit::Second)};
  if (u == "ms")
    return {true, 1e-3, static_cast<int>(TimeUnit::Millisecond)};
  if (u == "us")
    return {true, 1e-6, static_cast<int>(TimeUnit::Microsecond)};
  return {};
}
UnitMatch gyroUnit(const std::string& u) {
  if (u.empty() || u == "rad/s" || u == "rad s")
    return {true, 1.0, static_cast<int>(GyroUnit::RadPerSecond)};
  if (u == "deg/s" || u == "dps" || u == "\xC2\xB0/s" || u == "deg s")
    return {true, kDegToRad, static_cast<int>(GyroUnit::DegPerSecond)};
  return {};
}
UnitMatch accelUnit(const std::string& u) {
  if (u.empty() || u == "m/s^2" || u == "m/s2" || u == "m/s\xC2\xB2" || u == "m s^2")
    return {true, 1.0, static_cast<int>(AccelUnit::MeterPerSecond2)};
  if (u == "g")
    return {true, kStandardGravity_m_s2, static_cast<int>(AccelUnit::StandardGravity)};
  return {};
}
UnitMatch magUnit(const std::string& u) {
  if (u.empty() || u == "ut")
    return {true, 1.0, static_cast<int>(MagUnit::MicroTesla)};
  if (u == "nt")
    return {true, 1e-3, static_cast<int>(MagUnit::NanoTesla)};
  if (u == "gauss" || u == "ga")
    return {true, 100.0, static_cast<int>(MagUnit::Gauss)};
  return {};
}

double timeFactor(TimeUnit u) {
  return u == TimeUnit::Second ? 1.0 : u == TimeUnit::Millisecond ? 1e-3 : 1e-6;
}
double gyroFactor(GyroUnit u) {
  return u == GyroUnit::RadPerSecond ? 1.0 : kDegToRad;
}
double accelFactor(AccelUnit u) {
  return u == AccelUnit::MeterPerSecond2 ? 1.0 : kStandardGravity_m_s2;
}
double magFactor(MagUnit u) {
  return u == MagUnit::MicroTesla ? 1.0 : u == MagUnit::NanoTesla ? 1e-3 : 100.0;
}

}  // namespace

CsvHeaderResult parseCsvHeader(std::string_view line, const CsvUnitOverrides& overrides) {
  CsvHeaderResult r;
  CsvSchema& s = r.schema;
  // Units found per quantity (first column that states one), to compare with overrides.
  std::optional<int> unit_code[6];
  std::optional<double> unit_factor[6];
  int col = 0;
  std::size_t start = 0;
  int recognised = 0;
  while (start <= line.size()) {
    const std::size_t comma = std::min(line.find(',', start), line.size());
    const std::string field = normalise(trim(line.substr(start, comma - start)));
    std::string name, unit;
    splitUnit(field, name, unit);
    const Column c = classify(name);
    if (c.q != Quantity::None) {
      ++recognised;
      UnitMatch m{true, 1.0, 0};
      switch (c.q) {
        case Quantity::Time:
          m = timeUnit(unit);
          s.time_col = col;
          break;
        case Quantity::Gyro:
          m = gyroUnit(unit);
          s.gyro_col[c.axis] = col;
          break;
        case Quantity::Accel:
          m = accelUnit(unit);
          s.accel_col[c.axis] = col;
          break;
        case Quantity::Mag:
          m = magUnit(unit);
          s.mag_col[c.axis] = col;
          break;
        case Quantity::Temp:
          s.temp_col = col;
          break;
        case Quantity::None:
          break;
      }
      if (!m.known) {
        r.error = "unknown unit '" + unit + "' in column " + std::to_string(col + 1) + " ('" +
                  std::string(trim(line.substr(start, comma - start))) + "')";
        return r;
      }
      const auto qi = static_cast<int>(c.q);
      if (!unit.empty()) {
        if (unit_factor[qi] && *unit_factor[qi] != m.factor) {
          r.error =
              "columns of one sensor in different units (column " + std::to_string(col + 1) + ")";
          return r;
        }
        unit_code[qi] = m.code;
        unit_factor[qi] = m.factor;
      }
      s.fusion_style = s.fusion_style || c.long_name;
    }
    ++col;
    if (comma == line.size())
      break;
    start = comma + 1;
  }
  s.columns = col;
  if (recognised == 0) {
    r.error = "not a sensor CSV header (no column named t, gx..gz, ax..az, mx..mz or similar)";
    return r;
  }
  if (s.time_col < 0) {
    r.error = "no time column (t or 'Time (s)')";
    return r;
  }
  auto complete = [](const std::array<int, 3>& c) { return c[0] >= 0 && c[1] >= 0 && c[2] >= 0; };
  auto any = [](const std::array<int, 3>& c) { return c[0] >= 0 || c[1] >= 0 || c[2] >= 0; };
  if ((any(s.gyro_col) || any(s.accel_col)) && !(complete(s.gyro_col) && complete(s.accel_col))) {
    r.error = "IMU columns incomplete: need all of gx,gy,gz,ax,ay,az";
    return r;
  }
  if (any(s.mag_col) && !complete(s.mag_col)) {
    r.error = "magnetometer columns incomplete: need all of mx,my,mz";
    return r;
  }
  if (!complete(s.gyro_col) && !complete(s.mag_col)) {
    r.error = "neither IMU nor magnetometer columns";
    return r;
  }
  // Factors: header unit (SI when absent), then overrides.
  const auto ti = static_cast<int>(Quantity::Time), gi = static_cast<int>(Quantity::Gyro),
             ai = static_cast<int>(Quantity::Accel), mi = static_cast<int>(Quantity::Mag);
  s.time_to_s = unit_factor[ti].value_or(1.0);
  s.gyro_to_rad_s = unit_factor[gi].value_or(1.0);
  s.accel_to_m_s2 = unit_factor[ai].value_or(1.0);
  s.mag_to_uT = unit_factor[mi].value_or(1.0);
  auto apply = [&](const auto& override_unit, int qi, auto factor, double& target,
                   const char* what) {
    if (!override_unit)
      return;
    if (unit_code[qi] && *unit_code[qi] != static_cast<int>(*override_unit))
      r.warnings.push_back(std::string(what) +
                           ": the unit given in the options overrides the one in the header");
    target = factor(*override_unit);
  };
  apply(overrides.time, ti, timeFactor, s.time_to_s, "time");
  apply(overrides.gyro, gi, gyroFactor, s.gyro_to_rad_s, "gyroscope");
  apply(overrides.accel, ai, accelFactor, s.accel_to_m_s2, "accelerometer");
  apply(overrides.mag, mi, magFactor, s.mag_to_uT, "magnetometer");
  r.ok = true;
  return r;
}

namespace {

enum class Field { Value, Empty, Bad };

Field parseField(std::string_view f, double& v) {
  f = trim(f);
  if (f.empty())
    return Field::Empty;
  if (f.front() == '+')
    f.remove_prefix(1);
  const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc{} || p != f.data() + f.size() || !std::isfinite(v))
    return Field::Bad;
  return Field::Value;
}

}  // namespace

CsvRow parseCsvRow(std::string_view line, const CsvSchema& s) {
  CsvRow row;
  // Split without allocating: the schema never has more than a few dozen columns.
  constexpr int kMaxColumns = 64;
  std::string_view fields[kMaxColumns];
  int n = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (n == kMaxColumns) {
      row.error = "more than 64 fields";
      return row;
    }
    fields[n++] = line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  if (n != s.columns) {
    row.error = n < s.columns ? "fewer fields than the header" : "more fields than the header";
    return row;
  }
  double t = 0;
  if (parseField(fields[s.time_col], t) != Field::Value) {
    row.error = "time is missing or not a finite number";
    return row;
  }
  row.t_s = t * s.time_to_s;
  // Reads a triple: all empty = no sample, all numbers = sample, anything else = bad row.
  auto triple = [&](const std::array<int, 3>& cols, Eigen::Vector3d& out, bool& present) {
    int empty = 0;
    for (int i = 0; i < 3; ++i) {
      const Field f = parseField(fields[cols[i]], out[i]);
      if (f == Field::Bad)
        return false;
      empty += f == Field::Empty;
    }
    present = empty == 0;
    return empty == 0 || empty == 3;
  };
  if (s.has_imu()) {
    Eigen::Vector3d g, a;
    bool g_ok = false, a_ok = false;
    if (!triple(s.gyro_col, g, g_ok) || !triple(s.accel_col, a, a_ok)) {
      row.error = "IMU field not a finite number, or only some gyro/accel fields filled";
      return row;
    }
    if (g_ok != a_ok) {
      row.error = "gyroscope and accelerometer must both be filled or both be empty";
      return row;
    }
    if (g_ok) {
      ImuSample imu;
      imu.t_s = row.t_s;
      imu.gyro_body_rad_s = g * s.gyro_to_rad_s;
      imu.acc_body_m_s2 = a * s.accel_to_m_s2;
      imu.temperature_c = std::numeric_limits<double>::quiet_NaN();
      if (s.temp_col >= 0) {
        double temp = 0;
        if (parseField(fields[s.temp_col], temp) == Field::Value)
          imu.temperature_c = temp;
      }
      row.imu = imu;
    }
  }
  if (s.has_mag()) {
    Eigen::Vector3d m;
    bool m_ok = false;
    if (!triple(s.mag_col, m, m_ok)) {
      row.error = "magnetometer field not a finite number, or only some of mx,my,mz filled";
      return row;
    }
    if (m_ok)
      row.mag = MagSample{row.t_s, m * s.mag_to_uT};
  }
  row.ok = true;
  return row;
}

}  // namespace sins::wire
