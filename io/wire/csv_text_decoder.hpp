#pragma once
// Incremental decoder of a CSV text stream (header line first, then rows; see csv_schema.hpp)
// into the same events as the binary decoder.
#include <optional>
#include <string>
#include <vector>

#include "io/wire/csv_schema.hpp"
#include "io/wire/events.hpp"
#include "io/wire/line_splitter.hpp"
#include "io/wire/mag_change_filter.hpp"

namespace sins::wire {

struct CsvTextDecoderParams {
  CsvUnitOverrides units;                    ///< units forced over the header's
  MagHoldMode mag_hold = MagHoldMode::Auto;  ///< drop repeated magnetometer values
};

class CsvTextDecoder {
 public:
  explicit CsvTextDecoder(CsvTextDecoderParams params = {}) : params_(params) {}
  void feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out);
  const DecoderCounters& counters() const { return counters_; }
  std::size_t pendingBytes() const { return lines_.pendingBytes(); }
  /// The header in use, once one has been seen.
  const std::optional<CsvSchema>& schema() const { return schema_; }
  /// Why the last rejected line was rejected (empty if none was).
  const char* lastError() const { return last_error_; }

 private:
  void onLine(std::string_view line, std::vector<Event>& out);

  CsvTextDecoderParams params_;
  DecoderCounters counters_;
  LineSplitter lines_;
  std::optional<CsvSchema> schema_;
  bool drop_repeated_mag_ = false;
  MagChangeFilter mag_filter_;
  std::uint64_t rows_ = 0;
  const char* last_error_ = "";
};

}  // namespace sins::wire
