#include "io/wire/sensor_file_import.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "io/wire/binary_decoder.hpp"
#include "io/wire/raw_text.hpp"

namespace sins::wire {

namespace {

class Importer {
 public:
  Importer(const ImportOptions& o, ImportResult& r) : opt_(o), r_(r) {}

  void warn(std::size_t line, std::string text) {
    if (r_.warnings.size() < opt_.max_warnings)
      r_.warnings.push_back({line, std::move(text)});
    else
      ++r_.warnings_not_stored;
  }

  // Calls f(line_number, line) for every non-empty line; \n, \r\n and \r end lines.
  template <class F>
  static void forEachLine(std::string_view s, F&& f) {
    std::size_t line_no = 1, start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i) {
      if (i < s.size() && s[i] != '\n' && s[i] != '\r')
        continue;
      if (i > start)
        f(line_no, s.substr(start, i - start));
      if (i < s.size() && s[i] == '\r' && i + 1 < s.size() && s[i + 1] == '\n')
        ++i;
      ++line_no;
      start = i + 1;
    }
  }

  void csv(std::string_view s) {
    std::optional<CsvSchema> schema;
    bool hold = false;
    MagChangeFilter filter;
    forEachLine(s, [&](std::size_t no, std::string_view line) {
      if (!r_.error.empty() || line.front() == '#')
        return;
      if (!schema) {
        const CsvHeaderResult h = parseCsvHeader(line, opt_.units);
        if (!h.ok) {
          r_.error = "line " + std::to_string(no) + ": " + h.error;
          return;
        }
        for (const auto& w : h.warnings)
          warn(no, w);
        schema = h.schema;
        hold = opt_.mag_hold == MagHoldMode::On ||
               (opt_.mag_hold == MagHoldMode::Auto && h.schema.fusion_style);
        return;
      }
      ++r_.rows;
      const CsvRow row = parseCsvRow(line, *schema);
      if (!row.ok) {
        ++r_.bad_rows;
        warn(no, row.error);
        return;
      }
      if (row.imu)
        r_.imu.push_back(*row.imu);
      if (row.mag && (!hold || filter.isNew(*row.mag)))
        r_.mag.push_back(*row.mag);
    });
  }

  void raw(std::string_view s) {
    std::size_t other = 0, first_other = 0;
    forEachLine(s, [&](std::size_t no, std::string_view line) {
      if (!isRawLine(line)) {
        if (other++ == 0)
          first_other = no;
        return;
      }
      ++r_.rows;
      const auto counts = parseRawLine(line);
      if (!counts) {
        ++r_.bad_rows;
        warn(no, "malformed Raw: line (need nine integers)");
        return;
      }
      const double t = static_cast<double>(r_.imu.size()) / opt_.raw_sample_rate_hz;
      r_.imu.push_back(rawToImu(*counts, t));
      r_.mag.push_back(rawToMag(*counts, t));
    });
    if (other > 0)
      warn(first_other, std::to_string(other) + " line(s) that are not Raw: lines were skipped");
  }

  void binary(std::string_view s) {
    BinaryDecoder d;
    std::vector<Event> events;
    d.feed(reinterpret_cast<const std::uint8_t*>(s.data()), s.size(), events);
    for (const Event& e : events) {
      if (const auto* imu = std::get_if<ImuEvent>(&e))
        r_.imu.push_back(imu->sample);
      else if (const auto* mag = std::get_if<MagEvent>(&e))
        r_.mag.push_back(mag->sample);
    }
    const DecoderCounters& c = d.counters();
    r_.rows = c.frames;
    if (c.garbage_bytes > 0)
      warn(0, std::to_string(c.garbage_bytes) + " bytes outside valid frames (" +
                  std::to_string(c.crc_errors) + " CRC errors, " + std::to_string(c.bad_lengths) +
                  " bad lengths)");
    if (c.lost_samples > 0)
      warn(0, std::to_string(c.lost_samples) + " IMU samples missing (DATA_CNTR gaps)");
    if (d.pendingBytes() > 0)
      warn(0, "file ends inside a frame (" + std::to_string(d.pendingBytes()) + " bytes)");
  }

  template <class Sample>
  void timeOrder(std::vector<Sample>& v, const char* what) {
    const auto bad = std::adjacent_find(
        v.begin(), v.end(), [](const Sample& a, const Sample& b) { return b.t_s < a.t_s; });
    if (bad == v.end())
      return;
    warn(0, std::string(what) + " samples not in time order (first at t = " +
                std::to_string(bad->t_s) + " s); sorted");
    std::stable_sort(v.begin(), v.end(),
                     [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
  }

 private:
  const ImportOptions& opt_;
  ImportResult& r_;
};

}  // namespace

ImportResult importSensorText(std::string_view content, const ImportOptions& options) {
  ImportResult r;
  r.format = options.format;
  if (r.format == StreamFormat::Auto) {
    const std::size_t probe = std::min<std::size_t>(content.size(), 1u << 16);
    r.format = detectFormat(reinterpret_cast<const std::uint8_t*>(content.data()), probe);
    // Text whose first line has commas is read as CSV, so a bad header gets a precise error
    // (this also covers a file that is only a header without a line end).
    const std::string_view first = content.substr(0, content.find_first_of("\r\n"));
    if (r.format == StreamFormat::Auto && first.find(',') != std::string_view::npos &&
        !isRawLine(first))
      r.format = StreamFormat::Csv;
  }
  Importer im(options, r);
  switch (r.format) {
    case StreamFormat::Csv:
      im.csv(content);
      break;
    case StreamFormat::RawText:
      im.raw(content);
      break;
    case StreamFormat::Binary:
      im.binary(content);
      break;
    case StreamFormat::Auto:
      r.error = "unrecognised content: no CSV header, no Raw: line and no valid binary frame";
      return r;
  }
  if (!r.error.empty())
    return r;
  if (r.imu.empty() && r.mag.empty()) {
    r.error =
        r.rows == 0 ? "no data rows" : "no valid samples in " + std::to_string(r.rows) + " rows";
    return r;
  }
  im.timeOrder(r.imu, "IMU");
  im.timeOrder(r.mag, "magnetometer");
  r.ok = true;
  return r;
}

ImportResult importSensorFile(const std::string& path, const ImportOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ImportResult r;
    r.error = "cannot open '" + path + "'";
    return r;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    ImportResult r;
    r.error = "read error in '" + path + "'";
    return r;
  }
  ImportResult r = importSensorText(buf.str(), options);
  if (!r.ok)
    r.error = path + ": " + r.error;
  return r;
}

}  // namespace sins::wire
