// libFuzzer target: the noise-tuning file reader (key = value). Whatever parses must write back
// and parse again; whatever fails must say why.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/analysis/noise_tuning.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const sins::analysis::NoiseTuningParse r = sins::analysis::parseNoiseTuning(text);
  if (!r.ok) {
    SINS_FUZZ_CHECK(!r.error.empty());
    return 0;
  }
  const sins::analysis::NoiseTuningParse again =
      sins::analysis::parseNoiseTuning(sins::analysis::formatNoiseTuning(r.tuning));
  SINS_FUZZ_CHECK(again.ok);
  SINS_FUZZ_CHECK(again.tuning.sample_rate_hz == r.tuning.sample_rate_hz);
  SINS_FUZZ_CHECK(again.tuning.gyro_bias_rad_s == r.tuning.gyro_bias_rad_s);
  return 0;
}
