// libFuzzer target: the magnetometer calibration file readers (JSON, C header, INI; io/calib,
// Qt Core). The first byte picks the reader. Whatever is accepted must write back as JSON and
// read again; whatever is rejected must name a reason.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "io/calib/mag_calibration_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  sins::io::MagCalibrationFileResult r;
  switch (data[0] % 3) {
    case 0:
      r = sins::io::magCalibrationFromJson(text);
      break;
    case 1:
      r = sins::io::magCalibrationFromCHeader(text);
      break;
    default:
      r = sins::io::magCalibrationFromIni(text);
      break;
  }
  if (!r.ok) {
    SINS_FUZZ_CHECK(!r.error.empty());
    return 0;
  }
  const sins::io::MagCalibrationFileResult again =
      sins::io::magCalibrationFromJson(sins::io::magCalibrationToJson(r.record));
  if (!again.ok)
    std::fprintf(stderr, "accepted record does not read back: %s\n", again.error.c_str());
  SINS_FUZZ_CHECK(again.ok);
  return 0;
}
