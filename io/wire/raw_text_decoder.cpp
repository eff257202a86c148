#include "io/wire/raw_text_decoder.hpp"

#include "io/wire/raw_text.hpp"

namespace sins::wire {

void RawTextDecoder::feed(const std::uint8_t* data, std::size_t n, std::vector<Event>& out) {
  counters_.bytes += n;
  lines_.feed(
      data, n, [&](std::string_view line) { onLine(line, out); },
      [&](std::size_t bytes) {
        ++counters_.overlong_lines;
        counters_.garbage_bytes += bytes;
      });
}

void RawTextDecoder::onLine(std::string_view line, std::vector<Event>& out) {
  ++counters_.lines;
  if (!isRawLine(line)) {
    ++counters_.ignored_lines;  // Uni:, Cal1:, boot messages ...
    counters_.garbage_bytes += line.size();
    return;
  }
  const auto counts = parseRawLine(line);
  if (!counts) {
    ++counters_.bad_lines;
    counters_.garbage_bytes += line.size();
    return;
  }
  const double t_s = static_cast<double>(samples_) / params_.sample_rate_hz;
  ImuEvent imu;
  imu.sample = rawToImu(*counts, t_s);
  imu.sample.data_counter = static_cast<std::uint16_t>(samples_);
  imu.has_burst = false;
  MagEvent mag;
  mag.sample = rawToMag(*counts, t_s);
  mag.has_counts = false;
  out.emplace_back(imu);
  out.emplace_back(mag);
  ++samples_;
  ++counters_.frames;
  counters_.frame_bytes += line.size();
  ++counters_.imu_samples;
  ++counters_.mag_samples;
}

}  // namespace sins::wire
