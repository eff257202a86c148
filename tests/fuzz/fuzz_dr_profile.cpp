// libFuzzer target: the dead-reckoning profile reader (key = value). Whatever parses must write
// back and parse to the same parameters; whatever fails must say why.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/dr/profile.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const sins::dr::ProfileResult r = sins::dr::parseProfile(text, "fuzz");
  if (!r.ok) {
    SINS_FUZZ_CHECK(!r.error.empty());
    return 0;
  }
  const sins::dr::ProfileResult again =
      sins::dr::parseProfile(sins::dr::formatProfile(r.profile), "round trip");
  SINS_FUZZ_CHECK(again.ok);
  SINS_FUZZ_CHECK(sins::dr::sameParams(again.profile.params, r.profile.params));
  return 0;
}
