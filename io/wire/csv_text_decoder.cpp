#include "io/wire/csv_text_decoder.hpp"

namespace sins::wire {

void CsvTextDecoder::feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out) {
  counters_.bytes += n;
  lines_.feed(
      data, n, [&](std::string_view line) { onLine(line, out); },
      [&](std::size_t bytes) {
        ++counters_.overlong_lines;
        counters_.garbage_bytes += bytes;
      });
}

void CsvTextDecoder::onLine(std::string_view line, std::vector<Event>& out) {
  ++counters_.lines;
  if (!line.empty() && line.front() == '#') {
    ++counters_.ignored_lines;
    return;
  }
  CsvRow row;
  if (schema_)
    row = parseCsvRow(line, *schema_);
  if (!row.ok) {
    // Not a row: maybe a (new) header, e.g. the device restarted or files were concatenated.
    const CsvHeaderResult header = parseCsvHeader(line, params_.units);
    if (header.ok) {
      schema_ = header.schema;
      drop_repeated_mag_ = params_.mag_hold == MagHoldMode::On ||
                           (params_.mag_hold == MagHoldMode::Auto && header.schema.fusion_style);
      mag_filter_.reset();
      ++counters_.ignored_lines;
      return;
    }
    counters_.garbage_bytes += line.size();
    if (schema_) {
      ++counters_.bad_lines;
      last_error_ = row.error;
    } else {
      ++counters_.ignored_lines;  // text before the header
    }
    return;
  }
  ++counters_.frames;
  counters_.frame_bytes += line.size();
  if (row.imu) {
    ImuEvent e;
    e.sample = *row.imu;
    e.sample.data_counter = static_cast<std::uint16_t>(rows_);
    e.has_burst = false;
    out.emplace_back(e);
    ++counters_.imu_samples;
  }
  if (row.mag && (!drop_repeated_mag_ || mag_filter_.isNew(*row.mag))) {
    MagEvent e;
    e.sample = *row.mag;
    e.has_counts = false;
    out.emplace_back(e);
    ++counters_.mag_samples;
  }
  ++rows_;
}

}  // namespace sins::wire
