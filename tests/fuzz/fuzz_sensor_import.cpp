// libFuzzer target: the sensor file importer (project CSV, Fusion CSV, Raw: text, binary).
// The first byte picks the forced format (or auto-detection).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/wire/sensor_file_import.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  static constexpr sins::wire::StreamFormat kFormats[] = {
      sins::wire::StreamFormat::Auto, sins::wire::StreamFormat::Binary,
      sins::wire::StreamFormat::RawText, sins::wire::StreamFormat::Csv};
  sins::wire::ImportOptions options;
  options.format = kFormats[data[0] % 4];
  options.max_warnings = 8;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);

  const sins::wire::ImportResult r = sins::wire::importSensorText(text, options);
  if (!r.ok) {
    SINS_FUZZ_CHECK(!r.error.empty());  // a failure always says why
    return 0;
  }
  SINS_FUZZ_CHECK(r.warnings.size() <= options.max_warnings);
  SINS_FUZZ_CHECK(r.bad_rows <= r.rows);
  for (const auto& s : r.imu) {
    SINS_FUZZ_CHECK(std::isfinite(s.t_s));
    SINS_FUZZ_CHECK(s.gyro_body_rad_s.allFinite() && s.acc_body_m_s2.allFinite());
  }
  for (const auto& s : r.mag) {
    SINS_FUZZ_CHECK(std::isfinite(s.t_s));
    SINS_FUZZ_CHECK(s.mag_sensor_uT.allFinite());
  }
  return 0;
}
