#include "core/analysis/noise_tuning.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace sins::analysis {
namespace {

constexpr std::string_view kFormatKey = "format";
constexpr std::string_view kFormatValue = "sins-noise-tuning 1";

// One key of the file: where its value lives, how many numbers, and whether "none" (NaN) is
// allowed.
struct Field {
  std::string_view key;
  std::string_view comment;
  double* values;
  int count;
  bool may_be_none;
};

std::vector<Field> fields(NoiseTuning& t) {
  return {
      {"sample_rate_hz", "rate of the analysed capture, Hz", &t.sample_rate_hz, 1, false},
      {"duration_s", "length of the analysed capture, s", &t.duration_s, 1, false},
      {"gyro_bias_rad_s", "static mean (turn-on bias), x y z", t.gyro_bias_rad_s.data(), 3, false},
      {"gyro_variance_rad2_s2", "per-sample AC RMS^2 at sample_rate_hz (article R0 = Q0), x y z",
       t.gyro_variance_rad2_s2.data(), 3, false},
      {"gyro_noise_density_rad_s_sqrt_hz", "white rate noise, one-sided density",
       &t.gyro_noise_density_rad_s_sqrt_hz, 1, false},
      {"gyro_arw_rad_sqrt_s", "angle random walk N = Allan deviation at 1 s",
       &t.gyro_arw_rad_sqrt_s, 1, false},
      {"gyro_bias_instability_rad_s", "Allan minimum / 0.664", &t.gyro_bias_instability_rad_s, 1,
       false},
      {"gyro_bias_instability_tau_s", "tau of the Allan minimum, s", &t.gyro_bias_instability_tau_s,
       1, false},
      {"gyro_rate_random_walk_rad_s_sqrt_s", "K (slope +1/2 at 3 s); none = record too short",
       &t.gyro_rate_random_walk_rad_s_sqrt_s, 1, true},
      {"gyro_bias_walk_rad_s_sqrt_s", "random-walk bias state process noise (K, or B/sqrt(tau_B))",
       &t.gyro_bias_walk_rad_s_sqrt_s, 1, false},
      {"acc_mean_m_s2", "static mean specific force, x y z", t.acc_mean_m_s2.data(), 3, false},
      {"acc_variance_m2_s4", "per-sample AC RMS^2 at sample_rate_hz (article R0 = Q0), x y z",
       t.acc_variance_m2_s4.data(), 3, false},
      {"acc_noise_density_m_s2_sqrt_hz", "white acceleration noise, one-sided density",
       &t.acc_noise_density_m_s2_sqrt_hz, 1, false},
      {"acc_vrw_m_s_sqrt_s", "velocity random walk N = Allan deviation at 1 s",
       &t.acc_vrw_m_s_sqrt_s, 1, false},
      {"acc_bias_instability_m_s2", "Allan minimum / 0.664", &t.acc_bias_instability_m_s2, 1,
       false},
      {"acc_bias_instability_tau_s", "tau of the Allan minimum, s", &t.acc_bias_instability_tau_s,
       1, false},
      {"acc_random_walk_m_s2_sqrt_s", "K (slope +1/2 at 3 s); none = record too short",
       &t.acc_random_walk_m_s2_sqrt_s, 1, true},
      {"acc_bias_walk_m_s2_sqrt_s", "random-walk bias state process noise (K, or B/sqrt(tau_B))",
       &t.acc_bias_walk_m_s2_sqrt_s, 1, false},
  };
}

std::string formatNumber(double v) {
  if (std::isnan(v))
    return "none";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos)
    return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// Splits `value` into whitespace-separated numbers; false with `error` on anything else.
bool parseNumbers(std::string_view value, const Field& field, std::string& error) {
  std::vector<std::string_view> words;
  std::size_t pos = 0;
  while (pos < value.size()) {
    const auto start = value.find_first_not_of(" \t", pos);
    if (start == std::string_view::npos)
      break;
    const auto end = value.find_first_of(" \t", start);
    words.push_back(value.substr(start, end == std::string_view::npos ? end : end - start));
    pos = end == std::string_view::npos ? value.size() : end;
  }
  if (static_cast<int>(words.size()) != field.count) {
    error = "'" + std::string(field.key) + "' needs " + std::to_string(field.count) +
            (field.count == 1 ? " number" : " numbers (x y z)") + ", got " +
            std::to_string(words.size());
    return false;
  }
  for (int i = 0; i < field.count; ++i) {
    const std::string_view w = words[static_cast<std::size_t>(i)];
    if (w == "none" && field.may_be_none) {
      field.values[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    double v = 0.0;
    const auto result = std::from_chars(w.data(), w.data() + w.size(), v);
    if (result.ec != std::errc() || result.ptr != w.data() + w.size()) {
      error = "'" + std::string(w) + "' is not a number (key '" + std::string(field.key) + "')";
      return false;
    }
    if (!std::isfinite(v)) {
      error = "'" + std::string(field.key) + "' must be finite, got '" + std::string(w) + "'";
      return false;
    }
    field.values[i] = v;
  }
  return true;
}

}  // namespace

std::string formatNoiseTuning(const NoiseTuning& tuning) {
  NoiseTuning copy = tuning;
  std::string out =
      "# SINS Studio IMU noise tuning (from a static capture: sins-studio --headless "
      "characterize)\n"
      "# Densities are one-sided (datasheet convention); random walks are Allan deviations at "
      "1 s.\n";
  out += std::string(kFormatKey) + " = " + std::string(kFormatValue) + "\n";
  for (const Field& f : fields(copy)) {
    out += "\n# " + std::string(f.comment) + "\n" + std::string(f.key) + " =";
    for (int i = 0; i < f.count; ++i)
      out += " " + formatNumber(f.values[i]);
    out += "\n";
  }
  return out;
}

NoiseTuningParse parseNoiseTuning(std::string_view text) {
  NoiseTuningParse parse;
  std::vector<Field> table = fields(parse.tuning);
  std::vector<int> seen_on_line(table.size(), 0);
  bool format_seen = false;
  auto fail = [&parse](int line, const std::string& message) {
    parse.ok = false;
    parse.error_line = line;
    parse.error = (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + message;
    return parse;
  };
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto end = text.find('\n', pos);
    std::string_view line = text.substr(pos, end == std::string_view::npos ? end : end - pos);
    pos = end == std::string_view::npos ? text.size() + 1 : end + 1;
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim(line);
    if (line.empty())
      continue;
    const auto eq = line.find('=');
    if (eq == std::string_view::npos)
      return fail(line_number, "expected 'key = value', got '" + std::string(line) + "'");
    const std::string_view key = trim(line.substr(0, eq));
    const std::string_view value = trim(line.substr(eq + 1));
    if (key == kFormatKey) {
      if (value != kFormatValue)
        return fail(line_number, "unsupported format '" + std::string(value) + "' (expected '" +
                                     std::string(kFormatValue) + "')");
      format_seen = true;
      continue;
    }
    std::size_t index = 0;
    while (index < table.size() && table[index].key != key)
      ++index;
    if (index == table.size())
      return fail(line_number, "unknown key '" + std::string(key) + "'");
    if (seen_on_line[index] != 0)
      return fail(line_number, "key '" + std::string(key) + "' repeated (first on line " +
                                   std::to_string(seen_on_line[index]) + ")");
    seen_on_line[index] = line_number;
    std::string error;
    if (!parseNumbers(value, table[index], error))
      return fail(line_number, error);
  }
  if (!format_seen)
    return fail(0, "missing 'format = " + std::string(kFormatValue) + "' line");
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (seen_on_line[i] == 0)
      return fail(0, "missing key '" + std::string(table[i].key) + "'");
  }
  if (!(parse.tuning.sample_rate_hz > 0.0))
    return fail(seen_on_line[0], "sample_rate_hz must be positive");
  parse.ok = true;
  return parse;
}

NoiseTuningParse loadNoiseTuning(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    NoiseTuningParse parse;
    parse.error = "cannot open '" + path + "'";
    return parse;
  }
  std::ostringstream text;
  text << in.rdbuf();
  NoiseTuningParse parse = parseNoiseTuning(text.str());
  if (!parse.ok)
    parse.error = path + ": " + parse.error;
  return parse;
}

}  // namespace sins::analysis
